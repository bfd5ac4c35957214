#include "localization/sensor/ray_table.h"

#include <cmath>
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
  std::vector<double> cos_a(angles_), sin_a(angles_);
  for (int a = 0; a < angles_; ++a) {
    cos_a[a] = std::cos(2.0 * M_PI * a / angles_);
    sin_a[a] = std::sin(2.0 * M_PI * a / angles_);
  }
  auto fill = [&](std::size_t begin, std::size_t end) {
    for (std::size_t r = begin; r < end; ++r) {
      const int col = static_cast<int>(free_cells[r] % width_), row = static_cast<int>(free_cells[r] / width_);
      const Eigen::Vector2d c = grid.cell_center(col, row);
      for (int a = 0; a < angles_; ++a) {
        const double range = world::cast_ray_along(grid, c, cos_a[a], sin_a[a], max_range, &field).value_or(max_range);
        ranges_mm_[r * angles_ + a] = static_cast<std::uint16_t>(std::lround(std::min(range, max_range) * 1000.0));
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
