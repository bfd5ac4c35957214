#include "office_driver.h"

#include <algorithm>
#include <cmath>

#include "world/generators.h"
#include "world/random.h"
#include "world/ray_cast.h"

namespace localization_test {

std::shared_ptr<const world::OccupancyGrid> office_grid() {
  static const auto grid = std::make_shared<const world::OccupancyGrid>(world::rasterize(world::make_office()));
  return grid;
}

std::vector<Eigen::Vector2d> office_loop() {
  // Door centres of the default office: below 9.39; above 17.64 and 10.79;
  // the corridor is y in [4.2, 6.2].
  return {{7.0, 2.0},  {9.39, 2.5},  {9.39, 5.2},  {17.64, 5.2}, {17.64, 8.0},
          {18.5, 9.5}, {17.64, 8.0}, {17.64, 5.2}, {10.79, 5.2}, {10.79, 8.5},
          {12.5, 9.5}, {10.79, 8.5}, {10.79, 5.2}, {9.39, 5.2},  {9.39, 2.5}};
}

OfficeDriver::OfficeDriver(std::shared_ptr<const world::OccupancyGrid> grid, std::vector<Eigen::Vector2d> loop,
                           std::size_t start, const DriverOptions& options, std::uint64_t seed)
    : grid_(std::move(grid)), loop_(std::move(loop)), target_((start + 1) % loop_.size()), options_(options), rng_(seed) {
  const Eigen::Vector2d d = loop_[target_] - loop_[start];
  truth_ = world::Pose2(loop_[start].x(), loop_[start].y(), std::atan2(d.y(), d.x()));
  odometry_ = world::Pose2(0.0, 0.0, 0.0);
}

void OfficeDriver::kidnap(std::size_t waypoint) {
  const std::size_t next = (waypoint + 1) % loop_.size();
  const Eigen::Vector2d d = loop_[next] - loop_[waypoint];
  truth_ = world::Pose2(loop_[waypoint].x(), loop_[waypoint].y(), std::atan2(d.y(), d.x()));
  target_ = next;
}

void OfficeDriver::step() {
  // world/random.h, as the product draws: <random>'s normal_distribution is
  // implementation-defined, and the "N of 20 seeds" bounds must hold with
  // any standard library.
  const auto unit = [this] { return world::standard_normal(rng_); };
  constexpr int kSubsteps = 5;
  const double dt = options_.scan_period / kSubsteps;
  for (int k = 0; k < kSubsteps; ++k) {
    const Eigen::Vector2d to = loop_[target_] - truth_.translation();
    if (to.norm() < 0.05) target_ = (target_ + 1) % loop_.size();
    const double error = world::angle_difference(std::atan2(to.y(), to.x()), truth_.theta);
    // Turn on the spot when far off course, else drive and steer.
    const double v = std::abs(error) > 0.3 ? 0.0 : options_.speed * std::cos(error);
    const double w = std::clamp(3.0 * error, -options_.turn_rate, options_.turn_rate);
    const double forward = std::min(v * dt, to.norm()), turn = w * dt;
    truth_ = truth_.compose(world::Pose2(forward, 0.0, turn));
    const double noisy_forward = forward * (1.0 + options_.odometry_translation_noise * unit());
    const double noisy_turn = turn + std::abs(turn) * options_.odometry_rotation_noise * unit() +
                              forward * options_.odometry_drift * unit();
    odometry_ = odometry_.compose(world::Pose2(noisy_forward, 0.0, noisy_turn));
  }
  time_ += options_.scan_period;
}

world::LaserScan OfficeDriver::scan() {
  const auto noise = [this] { return options_.range_stddev * world::standard_normal(rng_); };
  world::LaserScan s;
  s.stamp = time_;
  s.angle_min = -M_PI / 2.0;
  s.angle_increment = M_PI / (options_.beams - 1);
  s.range_min = 0.05;
  s.range_max = options_.max_range;
  s.sensor_pose = world::Pose2(0.1, 0.0, 0.0);
  const world::Pose2 sensor = truth_.compose(s.sensor_pose);
  s.ranges.resize(options_.beams);
  for (int i = 0; i < options_.beams; ++i) {
    const auto r = world::cast_ray(*grid_, sensor.translation(), sensor.theta + s.beam_angle(i), options_.max_range);
    s.ranges[i] = r ? static_cast<float>(std::clamp(*r + noise(), 0.0, options_.max_range)) : static_cast<float>(options_.max_range);
  }
  return s;
}

}  // namespace localization_test
