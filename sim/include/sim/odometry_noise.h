#pragma once
// Simulated odometry: what the robot's own dead reckoning reports, given
// what its wheels and body really did. Two models (OdometryNoiseConfig):
// wheel encoders with scale error, slip and tick resolution, integrated like
// the robot's firmware does; or Thrun's alpha1..alpha4 applied to the true
// motion between two readings. Both keep a pose in the odometry frame, which
// starts at (0, 0, 0) where the robot starts: only differences between
// readings mean anything (world/measurements.h).

#include <cstdint>
#include <random>

#include "sim/config.h"
#include "world/pose2.h"

namespace sim {

class EncoderOdometry {
 public:
  EncoderOdometry(const EncoderNoiseConfig& noise, const RobotConfig& robot);

  // One physics step: the signed distances (metres) each wheel's rim really
  // rolled. The wheel's reading is distance * (1 + scale_error) plus
  // N(0, slip_sigma^2 * |distance|) (so the variance adds up with distance,
  // whatever the step), then counted in whole ticks. Dead reckoning uses the
  // same explicit Euler step as the physics (position along the old heading,
  // then the turn), so noise-free odometry follows the body exactly.
  void advance(double left_distance, double right_distance, std::mt19937_64& rng);

  const world::Pose2& pose() const { return pose_; }

 private:
  double wheel_reading(double distance, double scale_error, std::mt19937_64& rng) const;
  double quantized(double& angle_accumulated, double& ticks_seen, double reading) const;

  EncoderNoiseConfig noise_;
  double wheel_radius_;
  double odometry_wheel_base_;  // what the firmware believes, metres
  double left_angle_ = 0.0, right_angle_ = 0.0;   // radians the encoder shaft turned (as read)
  double left_ticks_ = 0.0, right_ticks_ = 0.0;   // whole ticks counted so far
  world::Pose2 pose_;
};

// Probabilistic Robotics 5.4, Table 5.6: a true motion (from one reading's
// pose to the next, in the first pose's frame) decomposed into rotation,
// translation, rotation, each perturbed with variance alpha-weighted squares.
// A motion shorter than 1 cm has no first rotation (as in ROS amcl), and
// backwards motion is weighted by its angle to the nearer axis direction.
class ThrunOdometryNoise {
 public:
  explicit ThrunOdometryNoise(const ThrunOdometryNoiseConfig& config) : config_(config) {}
  world::Pose2 perturb(const world::Pose2& true_motion, std::mt19937_64& rng) const;

 private:
  ThrunOdometryNoiseConfig config_;
};

}  // namespace sim
