#pragma once
// Precomputed expected ranges: for every FREE cell centre and each of
// `angles` evenly spaced directions, the distance to the first occupied cell
// (as world::cast_ray). Stored as 16-bit millimetres, one contiguous row per
// cell, so the beams of one particle read one or two cache lines. The angle
// count is lowered until the table fits the memory budget.

#include <cstdint>
#include <optional>
#include <vector>

#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace localization {

class ThreadPool;

class RayTable {
 public:
  static constexpr double kLongestRange = 65.5;  // metres: 16-bit millimetres

  // max_range in metres (<= kLongestRange); angles >= 8; max_bytes bounds the whole
  // table (ranges and cell index). Throws std::invalid_argument when even 8 angles do not fit.
  RayTable(const world::OccupancyGrid& grid, double max_range, int angles, double max_bytes, ThreadPool* pool);

  int angles() const { return angles_; }
  double max_range() const { return max_range_; }
  std::size_t memory_bytes() const;
  // Row of a cell, or -1 when the cell is not free (expected range 0).
  std::int32_t row_of(int col, int row) const { return row_of_cell_[static_cast<std::size_t>(row) * width_ + col]; }
  // Expected range in metres from the centre of table row `row` along
  // direction index `angle_index` in [0, angles).
  double range(std::int32_t row, int angle_index) const {
    return 0.001 * ranges_mm_[static_cast<std::size_t>(row) * angles_ + angle_index];
  }
  const std::uint16_t* row_data(std::int32_t row) const { return ranges_mm_.data() + static_cast<std::size_t>(row) * angles_; }
  // Index of the nearest tabulated direction to `angle_rad` (any value).
  int angle_index(double angle_rad) const;

 private:
  int width_ = 0, angles_ = 0;
  double max_range_ = 0.0;
  std::vector<std::int32_t> row_of_cell_;
  std::vector<std::uint16_t> ranges_mm_;
};

}  // namespace localization
