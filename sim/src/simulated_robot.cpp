#include "simulated_robot.h"

#include <algorithm>
#include <cmath>

#include "physics.h"
#include "sim/seeding.h"

namespace sim {
namespace {

long steps_for(double period_s, double physics_hz) { return std::max(1L, std::lround(period_s * physics_hz)); }

// The first robot's engines keep their names, so a lone robot's noise is as before.
std::uint64_t seed_for(std::uint64_t seed, const std::string& what, const RobotSetup& setup, std::size_t index) {
  return derive_seed(seed, index == 0 ? what : what + ":" + setup.id);
}

}  // namespace

SimulatedRobot::SimulatedRobot(const RobotSetup& setup, std::size_t index, std::uint64_t seed, double duration_s,
                               double physics_hz, const Physics& physics)
    : setup_(setup),
      index_(index),
      odometry_period_steps_(steps_for(1.0 / setup.odometry.rate, physics_hz)),
      laser_period_steps_(steps_for(1.0 / setup.laser.rate, physics_hz)),
      controller_(make_controller(setup.controller, setup.robot)),
      true_pose_(physics.robot_pose(index)),
      encoders_(setup.odometry.encoders, setup.robot),
      thrun_(setup.odometry.thrun),
      laser_noise_(setup.laser.noise, setup.laser.range_max),
      odometry_rng_(seed_for(seed, "odometry", setup, index)),
      odometry_faults_(schedule_odometry_faults(setup.odometry.faults, 0.0, duration_s,
                                                seed_for(seed, "odometry_faults", setup, index))),
      laser_rng_(seed_for(seed, "laser", setup, index)) {}

void SimulatedRobot::drive(double time, double step_s, Physics& physics) {
  const WheelSpeeds wanted = controller_->command(time, true_pose_);
  const RobotConfig& r = setup_.robot;
  const double max_change = r.max_wheel_acceleration * step_s;
  auto approach = [&](double current, double target) {
    target = std::clamp(target, -r.max_wheel_speed, r.max_wheel_speed);
    return current + std::clamp(target - current, -max_change, max_change);
  };
  wheels_ = {approach(wheels_.left, wanted.left), approach(wheels_.right, wanted.right)};
  physics.set_robot_velocity(0.5 * (wheels_.left + wheels_.right), (wheels_.right - wheels_.left) / r.wheel_base,
                             index_);
}

void SimulatedRobot::moved(const Physics& physics, double step_s) {
  const world::Pose2 before = true_pose_;
  true_pose_ = physics.robot_pose(index_);
  motion_since_reading_ = motion_since_reading_ * before.between(true_pose_);
  // The wheels turn as commanded even when a wall stops the body: they slip.
  encoders_.advance(wheels_.left * step_s, wheels_.right * step_s, odometry_rng_);
}

void SimulatedRobot::teleported(const Physics& physics) { true_pose_ = physics.robot_pose(index_); }

std::optional<world::OdometryReading> SimulatedRobot::odometry_reading(double stamp) {
  switch (setup_.odometry.model) {
    case OdometryNoiseConfig::Model::kEncoders:
      odometry_pose_ = encoders_.pose();
      break;
    case OdometryNoiseConfig::Model::kThrun:
      odometry_pose_ = odometry_pose_ * thrun_.perturb(motion_since_reading_, odometry_rng_);
      break;
    case OdometryNoiseConfig::Model::kNone:
      odometry_pose_ = odometry_pose_ * motion_since_reading_;
      break;
  }
  motion_since_reading_ = world::Pose2();
  // odometry_pose_ stays the model's; the faults change what is reported.
  std::optional<world::OdometryReading> reported =
      odometry_faults_.apply(world::OdometryReading{stamp, odometry_pose_});
  if (reported) reported->robot = index_;
  return reported;
}

world::LaserScan SimulatedRobot::scan(double stamp, const Physics& physics) {
  const LaserConfig& c = setup_.laser;
  world::LaserScan s;
  s.stamp = stamp;
  s.robot = index_;
  s.range_min = c.range_min;
  s.range_max = c.range_max;
  s.sensor_pose = c.mount;
  // A full circle would repeat its first beam at the end: spread n beams over n gaps.
  const bool full_circle = c.field_of_view >= 2.0 * M_PI - 1e-9;
  const int gaps = full_circle ? c.beam_count : c.beam_count - 1;
  s.angle_increment = gaps > 0 ? c.field_of_view / gaps : 0.0;
  s.angle_min = c.beam_count > 1 ? -0.5 * c.field_of_view : 0.0;
  if (beam_directions_.empty())
    for (int i = 0; i < c.beam_count; ++i) {
      const double a = s.beam_angle(static_cast<std::size_t>(i));
      beam_directions_.emplace_back(std::cos(a), std::sin(a));
    }
  const world::Pose2 sensor = true_pose_ * c.mount;
  // One rotation per scan instead of a sine and cosine per beam (a tenth of the laser's cost).
  const double cs = std::cos(sensor.theta), sn = std::sin(sensor.theta);
  s.ranges.resize(static_cast<std::size_t>(c.beam_count));
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const Eigen::Vector2d& d = beam_directions_[i];
    const Eigen::Vector2d direction(cs * d.x() - sn * d.y(), sn * d.x() + cs * d.y());
    const std::optional<double> hit = physics.cast_ray(sensor.translation(), direction, c.range_max, index_);
    s.ranges[i] = static_cast<float>(laser_noise_.sample(hit ? *hit : c.range_max, laser_rng_));
  }
  return s;
}

}  // namespace sim
