#include "localization/motion/odometry_model.h"

#include <algorithm>
#include <cmath>

#include "world/random.h"

namespace localization {

OdometryDelta OdometryMotionModel::decompose(const world::Pose2& previous, const world::Pose2& current) {
  OdometryDelta d;
  const double dx = current.x - previous.x, dy = current.y - previous.y;
  d.translation = std::hypot(dx, dy);
  d.rotation1 = d.translation < kMinTranslationForHeading
                    ? 0.0
                    : world::angle_difference(std::atan2(dy, dx), previous.theta);
  d.rotation2 = world::angle_difference(world::angle_difference(current.theta, previous.theta), d.rotation1);
  return d;
}

void OdometryMotionModel::set_motion(const OdometryDelta& delta) {
  delta_ = delta;
  // Driving backwards reads as a half turn, travel, half turn back; the noise
  // must follow the small turn actually made (amcl does the same).
  auto turn_size = [](double r) { return std::min(std::abs(r), std::abs(world::angle_difference(r, M_PI))); };
  const double r1 = turn_size(delta.rotation1), r2 = turn_size(delta.rotation2), t = delta.translation;
  const OdometryMotionParams& p = params_;
  rotation1_stddev_ = std::sqrt(p.rotation_noise_from_rotation * r1 * r1 + p.rotation_noise_from_translation * t * t);
  translation_stddev_ = std::sqrt(p.translation_noise_from_translation * t * t +
                                  p.translation_noise_from_rotation * (r1 * r1 + r2 * r2));
  rotation2_stddev_ = std::sqrt(p.rotation_noise_from_rotation * r2 * r2 + p.rotation_noise_from_translation * t * t);
}

void OdometryMotionModel::sample(double& x, double& y, double& theta, world::Mt19937_64& rng) const {
  // The ziggurat: three normals per particle per update were a third of
  // the update with the polar method (one draw each instead of 2.5, no log).
  const double rot1 = delta_.rotation1 - rotation1_stddev_ * world::standard_normal_ziggurat(rng);
  const double trans = delta_.translation - translation_stddev_ * world::standard_normal_ziggurat(rng);
  const double rot2 = delta_.rotation2 - rotation2_stddev_ * world::standard_normal_ziggurat(rng);
  const double heading = theta + rot1;
  x += trans * std::cos(heading);
  y += trans * std::sin(heading);
  theta = world::normalize_angle(heading + rot2);
}

}  // namespace localization
