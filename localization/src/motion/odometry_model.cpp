#include "localization/motion/odometry_model.h"

#include <algorithm>
#include <cmath>

#include "world/portable_math.h"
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

OdometryMotion OdometryMotionModel::operator()(const OdometryDelta& delta) const {
  OdometryMotion m;
  m.delta_ = delta;
  // Driving backwards reads as a half turn, travel, half turn back; the noise
  // must follow the small turn actually made (amcl does the same).
  auto turn_size = [](double r) { return std::min(std::abs(r), std::abs(world::angle_difference(r, M_PI))); };
  const double r1 = turn_size(delta.rotation1), r2 = turn_size(delta.rotation2), t = delta.translation;
  const OdometryMotionParams& p = params_;
  m.rotation1_stddev_ = std::sqrt(p.rotation_noise_from_rotation * r1 * r1 + p.rotation_noise_from_translation * t * t);
  m.translation_stddev_ = std::sqrt(p.translation_noise_from_translation * t * t +
                                    p.translation_noise_from_rotation * (r1 * r1 + r2 * r2));
  m.rotation2_stddev_ = std::sqrt(p.rotation_noise_from_rotation * r2 * r2 + p.rotation_noise_from_translation * t * t);
  return m;
}

void OdometryMotion::sample(double& x, double& y, double& theta, world::Mt19937_64& rng) const {
  sample(&x, &y, &theta, 1, rng);
}

void OdometryMotion::sample(double* x, double* y, double* theta, std::size_t n, world::Mt19937_64& rng) const {
  // By chunks: the draws (the ziggurat: three normals per particle cost a
  // third of the update with the polar method), then the headings' sin
  // and cos several at a time (world/portable_math.h).
  constexpr std::size_t kChunk = 256;
  double normals[3 * kChunk], heading[kChunk], sin_heading[kChunk], cos_heading[kChunk];
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t m = std::min(kChunk, n - begin);
    // Per particle: rotation1's, the translation's, rotation2's.
    world::standard_normals_ziggurat(rng, normals, 3 * m);
    for (std::size_t i = 0; i < m; ++i)
      heading[i] = theta[begin + i] + (delta_.rotation1 - rotation1_stddev_ * normals[3 * i]);
    world::portable_sincos(heading, m, sin_heading, cos_heading);
    for (std::size_t i = 0; i < m; ++i) {
      const double trans = delta_.translation - translation_stddev_ * normals[3 * i + 1];
      const double rot2 = delta_.rotation2 - rotation2_stddev_ * normals[3 * i + 2];
      x[begin + i] += trans * cos_heading[i];
      y[begin + i] += trans * sin_heading[i];
      theta[begin + i] = world::normalize_angle(heading[i] + rot2);
    }
  }
}

}  // namespace localization
