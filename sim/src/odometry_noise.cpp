#include "sim/odometry_noise.h"

#include <cmath>

#include "sim/seeding.h"

namespace sim {

EncoderOdometry::EncoderOdometry(const EncoderNoiseConfig& noise, const RobotConfig& robot)
    : noise_(noise),
      wheel_radius_(robot.wheel_radius),
      odometry_wheel_base_(robot.wheel_base * (1.0 + noise.wheel_base_error)) {}

double EncoderOdometry::wheel_reading(double distance, double scale_error, std::mt19937_64& rng) const {
  double reading = distance * (1.0 + scale_error);
  if (noise_.slip_sigma > 0.0 && distance != 0.0)
    reading += noise_.slip_sigma * std::sqrt(std::abs(distance)) * standard_normal(rng);
  return reading;
}

double EncoderOdometry::quantized(double& angle, double& ticks_seen, double reading) const {
  if (noise_.ticks_per_revolution == 0) return reading;
  angle += reading / wheel_radius_;
  const double ticks_per_radian = noise_.ticks_per_revolution / (2.0 * M_PI);
  const double ticks = std::floor(angle * ticks_per_radian);
  const double delta_ticks = ticks - ticks_seen;
  ticks_seen = ticks;
  return delta_ticks / ticks_per_radian * wheel_radius_;
}

void EncoderOdometry::advance(double left_distance, double right_distance, std::mt19937_64& rng) {
  // Left first, then right: a fixed order keeps the noise stream reproducible.
  const double left_read = wheel_reading(left_distance, noise_.left_scale_error, rng);
  const double right_read = wheel_reading(right_distance, noise_.right_scale_error, rng);
  const double left = quantized(left_angle_, left_ticks_, left_read);
  const double right = quantized(right_angle_, right_ticks_, right_read);
  const double forward = 0.5 * (left + right);
  const double turn = (right - left) / odometry_wheel_base_;
  pose_ = world::Pose2(pose_.x + forward * std::cos(pose_.theta), pose_.y + forward * std::sin(pose_.theta),
                       pose_.theta + turn);
}

world::Pose2 ThrunOdometryNoise::perturb(const world::Pose2& motion, std::mt19937_64& rng) const {
  const double translation = std::hypot(motion.x, motion.y);
  const double rotation1 = translation < 0.01 ? 0.0 : std::atan2(motion.y, motion.x);
  const double rotation2 = world::angle_difference(motion.theta, rotation1);
  // Driving backwards is a small rotation, not a half turn, for the noise.
  const double r1 = std::min(std::abs(rotation1), std::abs(world::angle_difference(rotation1, M_PI)));
  const double r2 = std::min(std::abs(rotation2), std::abs(world::angle_difference(rotation2, M_PI)));
  const ThrunOdometryNoiseConfig& a = config_;
  auto draw = [&rng](double variance) { return std::sqrt(variance) * standard_normal(rng); };
  const double t2 = translation * translation;
  const double rot1_hat =
      rotation1 - draw(a.rotation_noise_from_rotation * r1 * r1 + a.rotation_noise_from_translation * t2);
  const double trans_hat = translation - draw(a.translation_noise_from_translation * t2 +
                                              a.translation_noise_from_rotation * (r1 * r1 + r2 * r2));
  const double rot2_hat =
      rotation2 - draw(a.rotation_noise_from_rotation * r2 * r2 + a.rotation_noise_from_translation * t2);
  return {trans_hat * std::cos(rot1_hat), trans_hat * std::sin(rot1_hat), rot1_hat + rot2_hat};
}

}  // namespace sim
