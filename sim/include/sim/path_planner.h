#pragma once
// Collision-free paths for a disc robot on an occupancy grid: A* over the
// cells the robot's centre may occupy, shortened by line of sight into a few
// long segments for the WaypointController.
//
// A cell is passable when it is free (unknown counts as blocked) and its
// centre is at least `clearance` metres from the nearest occupied cell centre
// (`field`, a world::DistanceField of `map` whose max_distance >= clearance).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/config.h"
#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace sim {

// How far the planner keeps a robot's centre from walls (metres): its
// footprint plus a margin for the grid (cells are tested at their centres,
// walls rasterized to whole cells: ~0.05 m at 0.05 m cells) and for the
// controller's cutting and rounding of corners.
inline double planning_clearance(const RobotConfig& robot, double safety_margin = 0.1) {
  return robot.description.footprint_radius + safety_margin;
}

bool passable(const world::OccupancyGrid& map, const world::DistanceField& field, const Eigen::Vector2d& point,
              double clearance);

// True when every point of the straight segment a -> b (world frame, metres)
// is passable (checked every quarter cell).
bool segment_clear(const world::OccupancyGrid& map, const world::DistanceField& field, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b, double clearance);

// Waypoints from `from` to `to` (both included, world frame, metres), every
// segment between them passable, or nothing when `to` is not passable or
// cannot be reached. A* on 8 neighbours (no cutting past blocked corners),
// ties broken by cell index, so the path depends only on the inputs.
// A `from` that is itself not passable (a start close to a wall) leaves
// straight for the nearest passable cell within `start_escape` metres whose
// segment from `from` crosses only free cells.
std::optional<std::vector<Eigen::Vector2d>> plan_path(const world::OccupancyGrid& map,
                                                      const world::DistanceField& field, const Eigen::Vector2d& from,
                                                      const Eigen::Vector2d& to, double clearance,
                                                      double start_escape = 0.5);

// Length of a polyline, metres.
double polyline_length(const std::vector<Eigen::Vector2d>& points);

}  // namespace sim
