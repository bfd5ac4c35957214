#pragma once
// Precomputed expected ranges: for every FREE cell centre and each of
// `angles` evenly spaced directions, the distance to the first occupied cell
// (as world::cast_ray). Stored as 16-bit millimetres, one contiguous row per
// cell, so the beams of one particle read one or two cache lines. The angle
// count is lowered until the table fits the memory budget.
//
// Filled lazily: the constructor casts nothing; fill() casts the rows a set
// of particles needs (the beam model's pre-pass before each sensor update),
// fill_all() every row. A row is a function of its cell alone (each ray is
// one world::RayCaster cast), so the table's entries are the same whichever
// rows are filled first, in whatever order and on however many threads; a
// run pays only for the cells its particles visit.

#include <cassert>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "world/occupancy_grid.h"
#include "world/ray_cast.h"

namespace localization {

class ThreadPool;

class RayTable {
 public:
  static constexpr double kLongestRange = 65.5;  // metres: 16-bit millimetres

  // max_range in metres (<= kLongestRange); angles >= 8; max_bytes bounds the whole
  // table (ranges and cell index). Throws std::invalid_argument when even 8 angles do not fit.
  // Casts no ray (a distance field and a copy of the grid: milliseconds).
  RayTable(const world::OccupancyGrid& grid, double max_range, int angles, double max_bytes);

  // Casts the rows in `rows` not cast yet (entries < 0 and repeats are
  // skipped), on `pool` when given and there are enough of them. Not
  // thread-safe: call it before, not during, a parallel read.
  // `instructions`: the caster's (tests and benchmarks force one; the same entries).
  using Instructions = world::RayCaster::Instructions;
  void fill(const std::vector<std::int32_t>& rows, ThreadPool* pool, Instructions instructions = Instructions::kBest);
  // Casts every row not cast yet.
  void fill_all(ThreadPool* pool, Instructions instructions = Instructions::kBest);
  bool filled(std::int32_t row) const { return filled_[static_cast<std::size_t>(row)] != 0; }
  std::size_t rows() const { return filled_.size(); }
  std::size_t filled_rows() const { return filled_count_; }

  int angles() const { return angles_; }
  double max_range() const { return max_range_; }
  // The budgeted bytes (ranges of every row and the cell index), whether or
  // not the rows are cast yet; an uncast row's pages are never touched. The
  // lazy bookkeeping (5 bytes per row) and the caster's copy of the grid
  // (4 bytes per cell) come on top.
  std::size_t memory_bytes() const;
  // Row of a cell, or -1 when the cell is not free (expected range 0).
  std::int32_t row_of(int col, int row) const { return row_of_cell_[static_cast<std::size_t>(row) * width_ + col]; }
  // Expected range in metres from the centre of table row `row` along
  // direction index `angle_index` in [0, angles). The row must be filled.
  double range(std::int32_t row, int angle_index) const { return 0.001 * row_data(row)[angle_index]; }
  const std::uint16_t* row_data(std::int32_t row) const {
    assert(row >= 0 && filled(row));
    return ranges_mm_.get() + static_cast<std::size_t>(row) * angles_;
  }
  // Index of the nearest tabulated direction to `angle_rad` (any value).
  int angle_index(double angle_rad) const;

 private:
  void cast_rows(const std::int32_t* rows, std::size_t n, Instructions instructions);

  int width_ = 0, angles_ = 0;
  double max_range_ = 0.0;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<std::int32_t> row_of_cell_;
  std::vector<std::uint32_t> cell_of_row_;
  std::vector<std::uint8_t> filled_;
  std::size_t filled_count_ = 0;
  // Default-initialised (not zeroed): the pages of rows never cast are never touched.
  std::unique_ptr<std::uint16_t[]> ranges_mm_;
  std::optional<world::RayCaster> caster_;
  std::vector<world::RayCaster::Direction> directions_;
};

}  // namespace localization
