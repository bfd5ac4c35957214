#include "localization/sensor/ray_table.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "localization/thread_pool.h"
#include "world/distance_field.h"

namespace localization {

namespace {

// std::lround(x) for x in [0, 65535.5) (a range in millimetres): the same
// integer without the libm call (x minus its truncation is exact).
std::uint16_t round_to_mm(double x) {
  const std::uint32_t whole = static_cast<std::uint32_t>(x);
  return static_cast<std::uint16_t>(whole + (x - whole >= 0.5 ? 1 : 0));
}

}  // namespace

RayTable::RayTable(const world::OccupancyGrid& grid, double max_range, int angles, double max_bytes)
    : width_(grid.width()), max_range_(max_range), resolution_(grid.resolution()), origin_(grid.origin()) {
  if (!(max_range > 0.0 && max_range <= kLongestRange)) throw std::invalid_argument("RayTable: max_range must be in (0, 65.5] m");
  row_of_cell_.assign(grid.cells().size(), -1);
  for (std::size_t i = 0; i < grid.cells().size(); ++i)
    if (grid.cells()[i] == world::OccupancyGrid::kFree) {
      row_of_cell_[i] = static_cast<std::int32_t>(cell_of_row_.size());
      cell_of_row_.push_back(static_cast<std::uint32_t>(i));
    }
  const double per_angle = std::max<double>(1.0, static_cast<double>(cell_of_row_.size()) * sizeof(std::uint16_t));
  // The budget covers the cell index too.
  const double index_bytes = static_cast<double>(row_of_cell_.size() * sizeof(std::int32_t));
  angles_ = std::min(angles, static_cast<int>(std::floor(std::max(0.0, max_bytes - index_bytes) / per_angle)));
  if (angles_ < 8) throw std::invalid_argument("RayTable: memory budget too small for 8 directions on this map");
  ranges_mm_.reset(new std::uint16_t[cell_of_row_.size() * static_cast<std::size_t>(angles_)]);
  filled_.assign(cell_of_row_.size(), 0);

  // The field only needs to see as far as the longest useful jump.
  const world::DistanceField field(grid, max_range);
  caster_.emplace(grid, &field);
  for (int a = 0; a < angles_; ++a)
    directions_.emplace_back(std::cos(2.0 * M_PI * a / angles_), std::sin(2.0 * M_PI * a / angles_));
}

void RayTable::cast_rows(const std::int32_t* rows, std::size_t n, Instructions instructions) {
  // In blocks of (mostly) neighbouring cells, one direction at a time: their
  // rays take similar paths, which the branch predictor learns, and a block
  // keeps cast_block's lanes full (the same casts in another order, so the
  // same entries).
  constexpr std::size_t kBlock = 256;
  world::RayCaster::Origin centre[kBlock];
  for (std::size_t b = 0; b < n; b += kBlock) {
    const std::size_t m = std::min(kBlock, n - b);
    for (std::size_t k = 0; k < m; ++k) {
      const std::uint32_t cell = cell_of_row_[static_cast<std::size_t>(rows[b + k])];
      const int col = static_cast<int>(cell % width_), row = static_cast<int>(cell / width_);
      // OccupancyGrid::cell_center.
      centre[k] = caster_->origin_of(origin_ + Eigen::Vector2d(col + 0.5, row + 0.5) * resolution_);
    }
    std::optional<double> hit[kBlock];
    for (int a = 0; a < angles_; ++a) {
      caster_->cast_block(centre, m, directions_[a], max_range_, hit, instructions);
      for (std::size_t k = 0; k < m; ++k) {
        const double range = hit[k].value_or(max_range_);
        ranges_mm_[static_cast<std::size_t>(rows[b + k]) * angles_ + a] =
            round_to_mm(std::min(range, max_range_) * 1000.0);
      }
    }
  }
}

void RayTable::fill(const std::vector<std::int32_t>& rows, ThreadPool* pool, Instructions instructions) {
  std::vector<std::int32_t> todo;
  for (std::int32_t r : rows) {
    if (r < 0) continue;
    assert(static_cast<std::size_t>(r) < filled_.size());
    if (filled_[static_cast<std::size_t>(r)]) continue;
    filled_[static_cast<std::size_t>(r)] = 1;  // read only after this call returns
    todo.push_back(r);
  }
  if (todo.empty()) return;
  // Raster order: neighbouring cells next to each other.
  std::sort(todo.begin(), todo.end());
  filled_count_ += todo.size();
  // Below a few blocks the hand-off costs more than it saves.
  if (pool != nullptr && pool->threads() > 1 && todo.size() >= 64)
    pool->parallel_for(todo.size(), [&](std::size_t begin, std::size_t end) {
      cast_rows(todo.data() + begin, end - begin, instructions);
    });
  else
    cast_rows(todo.data(), todo.size(), instructions);
}

void RayTable::fill_all(ThreadPool* pool, Instructions instructions) {
  std::vector<std::int32_t> all(filled_.size());
  for (std::size_t r = 0; r < all.size(); ++r) all[r] = static_cast<std::int32_t>(r);
  fill(all, pool, instructions);
}

std::size_t RayTable::memory_bytes() const {
  return cell_of_row_.size() * static_cast<std::size_t>(angles_) * sizeof(std::uint16_t) +
         row_of_cell_.size() * sizeof(std::int32_t);
}

int RayTable::angle_index(double angle_rad) const {
  const double scaled = angle_rad * (angles_ / (2.0 * M_PI));
  long k = std::lround(scaled) % angles_;
  if (k < 0) k += angles_;
  return static_cast<int>(k);
}

}  // namespace localization
