#pragma once
// Grid ray casting: the distance from a point along a direction to the first
// occupied cell, by exact cell traversal (Amanatides & Woo 1987), so a ray
// from (-4, 0) along +x to a wall whose face is at x = 0 reads exactly 4.0.

#include <Eigen/Core>
#include <optional>

#include "world/occupancy_grid.h"

namespace world {

// Distance in metres to the boundary of the first occupied cell, or nothing
// when the ray leaves the grid or passes max_range first. Starting inside an
// occupied cell reads 0.
std::optional<double> cast_ray(const OccupancyGrid& grid, const Eigen::Vector2d& origin, double angle_rad,
                               double max_range);

}  // namespace world
