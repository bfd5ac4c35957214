#include "world/ray_cast.h"

#include <cmath>
#include <limits>

namespace world {

std::optional<double> cast_ray(const OccupancyGrid& g, const Eigen::Vector2d& origin, double angle, double max_range) {
  const double res = g.resolution();
  const double dx = std::cos(angle), dy = std::sin(angle);
  // Position in cell units.
  double px = (origin.x() - g.origin().x()) / res, py = (origin.y() - g.origin().y()) / res;
  int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
  const double inf = std::numeric_limits<double>::infinity();
  const int step_c = dx > 0 ? 1 : -1, step_r = dy > 0 ? 1 : -1;
  const double t_delta_c = dx != 0 ? std::abs(1.0 / dx) : inf, t_delta_r = dy != 0 ? std::abs(1.0 / dy) : inf;
  double t_max_c = dx > 0 ? (col + 1 - px) * t_delta_c : (dx < 0 ? (px - col) * t_delta_c : inf);
  double t_max_r = dy > 0 ? (row + 1 - py) * t_delta_r : (dy < 0 ? (py - row) * t_delta_r : inf);
  const double t_limit = max_range / res;
  double t = 0.0;
  while (t <= t_limit) {
    if (!g.in_bounds(col, row)) return std::nullopt;
    if (g.at(col, row) == OccupancyGrid::kOccupied) return t * res;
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
