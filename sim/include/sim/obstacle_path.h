#pragma once
// Where a walking obstacle is after it has walked a given distance along its
// waypoints (loop: back to the first and round again; ping_pong: turn round
// at each end). Pure geometry, used by the simulator to steer the kinematic
// bodies and by tests to know where an obstacle must be.

#include <Eigen/Core>
#include <vector>

#include "sim/config.h"

namespace sim {

class ObstaclePath {
 public:
  ObstaclePath(std::vector<Eigen::Vector2d> waypoints, ObstacleConfig::Mode mode);

  // World position (metres) after walking `distance` metres from the first waypoint.
  Eigen::Vector2d position_at(double distance) const;
  // Metres of one cycle: the closed loop, or there and back again.
  double cycle_length() const { return cycle_; }

 private:
  std::vector<Eigen::Vector2d> points_;   // the cycle as a polyline, back to the start
  std::vector<double> cumulative_;        // distance at each point of points_
  double cycle_ = 0.0;
};

}  // namespace sim
