#pragma once
// A world small enough to work figures out by hand, for the filter parts'
// tests: 5 x 5 cells of 1 m from the origin, column 4 (x in [4, 5]) a wall.

#include <memory>
#include <utility>
#include <vector>

#include "localization/particles.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace localization_test {

inline std::shared_ptr<const world::OccupancyGrid> wall_grid() {
  auto g = std::make_shared<world::OccupancyGrid>(5, 5, 1.0, Eigen::Vector2d(0, 0));
  for (int r = 0; r < 5; ++r) g->set(4, r, world::OccupancyGrid::kOccupied);
  return g;
}

// Readings from angle_min by `increment`, range 0.1 to 10 m, the sensor at the robot's origin.
inline world::LaserScan hand_scan(std::vector<float> ranges, double angle_min, double increment) {
  world::LaserScan s;
  s.ranges = std::move(ranges);
  s.angle_min = angle_min;
  s.angle_increment = increment;
  s.range_min = 0.1;
  s.range_max = 10.0;
  return s;
}

// Particles at the given poses, uniform weights.
inline localization::ParticleSet particles_at(const std::vector<world::Pose2>& poses) {
  localization::ParticleSet p;
  p.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    p.x[i] = poses[i].x;
    p.y[i] = poses[i].y;
    p.theta[i] = poses[i].theta;
  }
  p.set_uniform_weights();
  return p;
}

}  // namespace localization_test
