#pragma once
// A small kinematic driver for filter tests (no Box2D, no sim/): a point
// robot follows a closed loop of waypoints through world::make_office(); the
// laser is world::cast_ray with Gaussian range noise; odometry integrates the
// true motion with seeded multiplicative noise.

#include <memory>
#include <random>
#include <vector>

#include "localization/config.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace localization_test {

struct DriverOptions {
  double speed = 0.3;             // m/s
  double turn_rate = 0.8;         // rad/s, at most
  double scan_period = 0.1;       // s (10 Hz laser and odometry)
  int beams = 181;                // over 180 degrees
  double max_range = 8.0;         // metres
  double range_stddev = 0.02;     // metres, laser noise
  double odometry_translation_noise = 0.05;  // stddev per metre travelled (fraction)
  double odometry_rotation_noise = 0.05;     // stddev per radian turned (fraction)
  double odometry_drift = 0.02;   // rad of heading noise per metre travelled
};

// The 0.05 m occupancy grid of the default office.
std::shared_ptr<const world::OccupancyGrid> office_grid();
// A closed loop through rooms and the corridor of the default office.
std::vector<Eigen::Vector2d> office_loop();

class OfficeDriver {
 public:
  // Starts at loop waypoint `start_waypoint`, facing the next one.
  OfficeDriver(std::shared_ptr<const world::OccupancyGrid> grid, std::vector<Eigen::Vector2d> loop,
               std::size_t start_waypoint, const DriverOptions& options, std::uint64_t seed);

  // Advances one scan period; then read truth(), odometry(), scan().
  void step();
  // Moves the true pose without telling the odometry (a kidnapping); the
  // robot continues from waypoint `waypoint`.
  void kidnap(std::size_t waypoint);

  double time() const { return time_; }
  const world::Pose2& truth() const { return truth_; }
  world::OdometryReading odometry() const { return {time_, odometry_}; }
  world::LaserScan scan();

 private:
  std::shared_ptr<const world::OccupancyGrid> grid_;
  std::vector<Eigen::Vector2d> loop_;
  std::size_t target_;
  DriverOptions options_;
  std::mt19937_64 rng_;
  double time_ = 0.0;
  world::Pose2 truth_, odometry_;
};

// A filter small enough for unit tests: 200..2000 particles (KLD on).
inline localization::MclConfig small_config() {
  localization::MclConfig c;
  c.min_particles = 200;
  c.max_particles = 2000;
  return c;
}

}  // namespace localization_test
