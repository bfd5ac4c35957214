#include "localization/sensor/ray_table.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/thread_pool.h"

namespace localization {

namespace {

// cast_ray_with_field along the unit direction (dx, dy).
std::optional<double> cast_direction(const world::OccupancyGrid& g, const world::DistanceField& field, double origin_x,
                                     double origin_y, double dx, double dy, double max_range) {
  const double res = g.resolution();
  const double px = (origin_x - g.origin().x()) / res, py = (origin_y - g.origin().y()) / res;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_c = dx > 0 ? 1 : -1, step_r = dy > 0 ? 1 : -1;
  const double t_delta_c = dx != 0 ? std::abs(1.0 / dx) : inf, t_delta_r = dy != 0 ? std::abs(1.0 / dy) : inf;
  const double t_limit = max_range / res;
  const double inverse_res = 1.0 / res;
  const std::vector<std::int8_t>& cells = g.cells();
  const std::vector<float>& dist = field.data();
  const int w = g.width();

  double t = 0.0;  // ray parameter in cells at which the current cell is entered (or jumped into)
  int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
  auto boundaries = [&](double& t_max_c, double& t_max_r) {
    const double x = px + t * dx, y = py + t * dy;
    t_max_c = dx > 0 ? t + (col + 1 - x) * t_delta_c : (dx < 0 ? t + (x - col) * t_delta_c : inf);
    t_max_r = dy > 0 ? t + (row + 1 - y) * t_delta_r : (dy < 0 ? t + (y - row) * t_delta_r : inf);
  };
  double t_max_c, t_max_r;
  boundaries(t_max_c, t_max_r);
  while (t <= t_limit) {
    if (!g.in_bounds(col, row)) return std::nullopt;
    const std::size_t i = static_cast<std::size_t>(row) * w + col;
    if (cells[i] == world::OccupancyGrid::kOccupied) return t * res;
    // Occupied cell centres are >= clearance cells from this cell's centre, so
    // no occupied cell comes within clearance - sqrt(2) of any point here.
    const double clearance = dist[i] * inverse_res;
    if (clearance >= 3.0) {
      t += clearance - 1.5;
      col = static_cast<int>(std::floor(px + t * dx));
      row = static_cast<int>(std::floor(py + t * dy));
      boundaries(t_max_c, t_max_r);
      continue;
    }
    if (t_max_c < t_max_r) {
      t = t_max_c;
      t_max_c += t_delta_c;
      col += step_c;
    } else {
      t = t_max_r;
      t_max_r += t_delta_r;
      row += step_r;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> cast_ray_with_field(const world::OccupancyGrid& g, const world::DistanceField& field,
                                          double origin_x, double origin_y, double angle, double max_range) {
  return cast_direction(g, field, origin_x, origin_y, std::cos(angle), std::sin(angle), max_range);
}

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
        const double range = cast_direction(grid, field, c.x(), c.y(), cos_a[a], sin_a[a], max_range).value_or(max_range);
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
