#pragma once
// Grid ray casting: the distance from a point along a direction to the first
// occupied cell, by exact cell traversal (Amanatides & Woo 1987), so a ray
// from (-4, 0) along +x to a wall whose face is at x = 0 reads exactly 4.0.

#include <Eigen/Core>
#include <optional>

#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace world {

// Distance in metres to the boundary of the first occupied cell, or nothing
// when the ray leaves the grid or passes max_range first. Starting inside an
// occupied cell reads 0.
//
// With `clearance` (a DistanceField built from `grid`) the ray jumps
// through open space: a cell whose centre is at least 3 cells from any
// occupied cell centre lets it skip ahead by that distance minus 1.5 cells,
// which never passes an occupied cell; near obstacles it traverses cell by
// cell as without, so the answer is the same to rounding (1e-9 m), only
// faster (the beam model's expected-range table casts millions of rays).
// A field of another grid throws std::invalid_argument.
std::optional<double> cast_ray(const OccupancyGrid& grid, const Eigen::Vector2d& origin, double angle_rad,
                               double max_range, const DistanceField* clearance = nullptr);
// The same along the unit direction (dx, dy), for callers that precompute it.
std::optional<double> cast_ray_along(const OccupancyGrid& grid, const Eigen::Vector2d& origin, double dx, double dy,
                                     double max_range, const DistanceField* clearance = nullptr);

}  // namespace world
