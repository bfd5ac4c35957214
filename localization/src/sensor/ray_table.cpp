#include "localization/sensor/ray_table.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/thread_pool.h"

namespace localization {

namespace {

struct Direction {
  double dx, dy, t_delta_c, t_delta_r;
  int step_c, step_r;
};

// world::cast_ray_along with the distance field, step for step and with the
// same floating-point operations in the same order (so the same range to the
// last bit), for a ray from a cell centre: the per-direction constants come
// precomputed, the cell's occupancy and clearance are one load, the bounds
// check is one unsigned compare per axis, and the cell-by-cell step is
// branch-free (its direction is data-dependent and mispredicts often).
struct Caster {
  const float* clear;  // metres; -1 for occupied
  int w, h;
  double t_limit, inverse_res, res;

  // Range in metres, or max_range when the ray leaves the grid or passes max_range.
  double cast(double px, double py, int col, int row, const Direction& d, double max_range) const {
    const double dx = d.dx, dy = d.dy;
    double t = 0.0, t_max_c, t_max_r;
    auto boundaries = [&] {
      const double x = px + t * dx, y = py + t * dy;
      t_max_c = dx > 0 ? t + (col + 1 - x) * d.t_delta_c : (dx < 0 ? t + (x - col) * d.t_delta_c : d.t_delta_c);
      t_max_r = dy > 0 ? t + (row + 1 - y) * d.t_delta_r : (dy < 0 ? t + (y - row) * d.t_delta_r : d.t_delta_r);
    };
    boundaries();
    while (t <= t_limit) {
      if (static_cast<unsigned>(col) >= static_cast<unsigned>(w) || static_cast<unsigned>(row) >= static_cast<unsigned>(h))
        return max_range;
      const float v = clear[static_cast<std::size_t>(row) * w + col];
      if (v < 0.0f) return t * res;
      const double cells_clear = v * inverse_res;
      if (cells_clear >= 3.0) {
        t += cells_clear - 1.5;
        col = static_cast<int>(std::floor(px + t * dx));
        row = static_cast<int>(std::floor(py + t * dy));
        boundaries();
        continue;
      }
      const bool along_c = t_max_c < t_max_r;
      t = along_c ? t_max_c : t_max_r;
      t_max_c = along_c ? t_max_c + d.t_delta_c : t_max_c;
      t_max_r = along_c ? t_max_r : t_max_r + d.t_delta_r;
      col += along_c ? d.step_c : 0;
      row += along_c ? 0 : d.step_r;
    }
    return max_range;
  }
};

}  // namespace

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
  // world::cast_ray_along's two lookups per step in one: the clearance in
  // metres, or -1 for an occupied cell.
  std::vector<float> clear(field.data());
  for (std::size_t i = 0; i < clear.size(); ++i)
    if (grid.cells()[i] == world::OccupancyGrid::kOccupied) clear[i] = -1.0f;
  std::vector<Direction> dirs(angles_);
  for (int a = 0; a < angles_; ++a) {
    Direction& d = dirs[a];
    d.dx = std::cos(2.0 * M_PI * a / angles_);
    d.dy = std::sin(2.0 * M_PI * a / angles_);
    const double inf = std::numeric_limits<double>::infinity();
    d.step_c = d.dx > 0 ? 1 : -1;
    d.step_r = d.dy > 0 ? 1 : -1;
    d.t_delta_c = d.dx != 0 ? std::abs(1.0 / d.dx) : inf;
    d.t_delta_r = d.dy != 0 ? std::abs(1.0 / d.dy) : inf;
  }
  const Caster caster{clear.data(), grid.width(), grid.height(), max_range / grid.resolution(), 1.0 / grid.resolution(),
                      grid.resolution()};
  // In blocks of neighbouring cells, one direction at a time: their rays
  // take similar paths, which the branch predictor learns (the same casts,
  // in another order, so the same table).
  auto fill = [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t kBlock = 32;
    double px[kBlock], py[kBlock];
    int cols[kBlock], rows[kBlock];
    for (std::size_t b = begin; b < end; b += kBlock) {
      const std::size_t n = std::min(kBlock, end - b);
      for (std::size_t k = 0; k < n; ++k) {
        cols[k] = static_cast<int>(free_cells[b + k] % width_);
        rows[k] = static_cast<int>(free_cells[b + k] / width_);
        const Eigen::Vector2d c = grid.cell_center(cols[k], rows[k]);
        px[k] = (c.x() - grid.origin().x()) / grid.resolution();
        py[k] = (c.y() - grid.origin().y()) / grid.resolution();
      }
      for (int a = 0; a < angles_; ++a)
        for (std::size_t k = 0; k < n; ++k) {
          const double range = caster.cast(px[k], py[k], cols[k], rows[k], dirs[a], max_range);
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
