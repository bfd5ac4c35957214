#include "world/ray_cast.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace world {

std::optional<double> cast_ray(const OccupancyGrid& g, const Eigen::Vector2d& origin, double angle, double max_range,
                               const DistanceField* clearance) {
  return cast_ray_along(g, origin, std::cos(angle), std::sin(angle), max_range, clearance);
}

std::optional<double> cast_ray_along(const OccupancyGrid& g, const Eigen::Vector2d& origin, double dx, double dy,
                                     double max_range, const DistanceField* clearance) {
  if (clearance && (clearance->width() != g.width() || clearance->height() != g.height() ||
                    clearance->resolution() != g.resolution() || clearance->origin() != g.origin()))
    throw std::invalid_argument("cast_ray: the clearance field was not built from this grid");
  const double res = g.resolution();
  // Position in cell units.
  const double px = (origin.x() - g.origin().x()) / res, py = (origin.y() - g.origin().y()) / res;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_c = dx > 0 ? 1 : -1, step_r = dy > 0 ? 1 : -1;
  const double t_delta_c = dx != 0 ? std::abs(1.0 / dx) : inf, t_delta_r = dy != 0 ? std::abs(1.0 / dy) : inf;
  const double t_limit = max_range / res;
  const double inverse_res = 1.0 / res;
  const std::vector<std::int8_t>& cells = g.cells();
  const int w = g.width();

  double t = 0.0;  // ray parameter in cells at which the current cell is entered (or jumped into)
  int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
  double t_max_c, t_max_r;  // parameters at which the ray crosses the next column / row boundary
  auto boundaries = [&] {
    const double x = px + t * dx, y = py + t * dy;
    t_max_c = dx > 0 ? t + (col + 1 - x) * t_delta_c : (dx < 0 ? t + (x - col) * t_delta_c : inf);
    t_max_r = dy > 0 ? t + (row + 1 - y) * t_delta_r : (dy < 0 ? t + (y - row) * t_delta_r : inf);
  };
  boundaries();
  while (t <= t_limit) {
    if (!g.in_bounds(col, row)) return std::nullopt;
    const std::size_t i = static_cast<std::size_t>(row) * w + col;
    if (cells[i] == OccupancyGrid::kOccupied) return t * res;
    if (clearance) {
      // Occupied cell centres are >= this many cells from this cell's centre,
      // so none comes within that minus sqrt(2) of any point in it.
      const double cells_clear = clearance->data()[i] * inverse_res;
      if (cells_clear >= 3.0) {
        t += cells_clear - 1.5;
        col = static_cast<int>(std::floor(px + t * dx));
        row = static_cast<int>(std::floor(py + t * dy));
        boundaries();
        continue;
      }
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

}  // namespace world
