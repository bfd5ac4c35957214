#include "localization/sensor/ray_table.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/thread_pool.h"
#include "world/ray_cast.h"

namespace localization {

RayTable::RayTable(const world::OccupancyGrid& grid, double max_range, int angles, double max_bytes,
                   ThreadPool* pool)
    : width_(grid.width()), max_range_(max_range) {
  if (!(max_range > 0.0 && max_range <= kLongestRange)) throw std::invalid_argument("RayTable: max_range must be in (0, 65.5] m");
  std::vector<std::size_t> free_cells;
  row_of_cell_.assign(grid.cells().size(), -1);
  for (std::size_t i = 0; i < grid.cells().size(); ++i)
    if (grid.cells()[i] == world::OccupancyGrid::kFree) {
      row_of_cell_[i] = static_cast<std::int32_t>(free_cells.size());
      free_cells.push_back(i);
    }
  const double per_angle = std::max<double>(1.0, static_cast<double>(free_cells.size()) * sizeof(std::uint16_t));
  // The budget covers the cell index too.
  const double index_bytes = static_cast<double>(row_of_cell_.size() * sizeof(std::int32_t));
  angles_ = std::min(angles, static_cast<int>(std::floor(std::max(0.0, max_bytes - index_bytes) / per_angle)));
  if (angles_ < 8) throw std::invalid_argument("RayTable: memory budget too small for 8 directions on this map");
  ranges_mm_.resize(free_cells.size() * static_cast<std::size_t>(angles_));

  // The field only needs to see as far as the longest useful jump.
  const world::DistanceField field(grid, max_range);
  const world::RayCaster caster(grid, &field);
  std::vector<world::RayCaster::Direction> dirs;
  for (int a = 0; a < angles_; ++a) dirs.emplace_back(std::cos(2.0 * M_PI * a / angles_), std::sin(2.0 * M_PI * a / angles_));
  // In blocks of neighbouring cells, one direction at a time: their rays
  // take similar paths, which the branch predictor learns (the same casts,
  // in another order, so the same table).
  auto fill = [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t kBlock = 32;
    world::RayCaster::Origin centre[kBlock];
    for (std::size_t b = begin; b < end; b += kBlock) {
      const std::size_t n = std::min(kBlock, end - b);
      for (std::size_t k = 0; k < n; ++k) {
        centre[k] = caster.origin_of(grid.cell_center(static_cast<int>(free_cells[b + k] % width_), static_cast<int>(free_cells[b + k] / width_)));
      }
      for (int a = 0; a < angles_; ++a)
        for (std::size_t k = 0; k < n; ++k) {
          const double range = caster.cast(centre[k], dirs[a], max_range).value_or(max_range);
          ranges_mm_[(b + k) * angles_ + a] = static_cast<std::uint16_t>(std::lround(std::min(range, max_range) * 1000.0));
        }
    }
  };
  if (pool != nullptr)
    pool->parallel_for(free_cells.size(), fill);
  else
    fill(0, free_cells.size());
}

std::size_t RayTable::memory_bytes() const {
  return ranges_mm_.size() * sizeof(std::uint16_t) + row_of_cell_.size() * sizeof(std::int32_t);
}

int RayTable::angle_index(double angle_rad) const {
  const double scaled = angle_rad * (angles_ / (2.0 * M_PI));
  long k = std::lround(scaled) % angles_;
  if (k < 0) k += angles_;
  return static_cast<int>(k);
}

}  // namespace localization
