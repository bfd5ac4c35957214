#pragma once
// The odometry motion model: sample_motion_model_odometry, Probabilistic
// Robotics 5.4, Table 5.6. The motion between two odometry poses is split
// into a first rotation, a translation and a second rotation, each perturbed
// by zero-mean Gaussian noise whose variance grows with the motion.

#include <random>

#include "world/pose2.h"
#include "world/random.h"

namespace localization {

struct OdometryMotionParams {
  // Also known as alpha1: rotation variance per squared rotation (rad^2 / rad^2).
  double rotation_noise_from_rotation = 0.1;
  // Also known as alpha2: rotation variance per squared translation (rad^2 / m^2).
  double rotation_noise_from_translation = 0.1;
  // Also known as alpha3: translation variance per squared translation (m^2 / m^2).
  double translation_noise_from_translation = 0.1;
  // Also known as alpha4: translation variance per squared rotation (m^2 / rad^2).
  double translation_noise_from_rotation = 0.1;
};

// The decomposition of one odometric motion (PR Table 5.6, lines 2-4).
struct OdometryDelta {
  double rotation1 = 0.0;    // radians, turn towards the direction of travel
  double translation = 0.0;  // metres
  double rotation2 = 0.0;    // radians, the remaining turn
};

// One odometric motion with the noise the model gives it: what moves the
// particles (PR Table 5.6, lines 5-10). A small value.
class OdometryMotion {
 public:
  // Moves (x, y, theta) by the noisy motion; theta stays in [-pi, pi).
  void sample(double& x, double& y, double& theta, world::Mt19937_64& rng) const;
  // The same for n particles (arrays), bit for bit n calls of the above
  // in order: the same draws, the same poses.
  void sample(double* x, double* y, double* theta, std::size_t n, world::Mt19937_64& rng) const;

  const OdometryDelta& delta() const { return delta_; }
  double rotation1_stddev() const { return rotation1_stddev_; }
  double translation_stddev() const { return translation_stddev_; }
  double rotation2_stddev() const { return rotation2_stddev_; }

 private:
  friend class OdometryMotionModel;
  OdometryDelta delta_;
  double rotation1_stddev_ = 0.0, translation_stddev_ = 0.0, rotation2_stddev_ = 0.0;  // radians, metres, radians
};

class OdometryMotionModel {
 public:
  explicit OdometryMotionModel(const OdometryMotionParams& params) : params_(params) {}

  // Below this travel the direction of travel is meaningless: rotation1 is
  // taken as 0 and the whole turn goes to rotation2 (as amcl does).
  static constexpr double kMinTranslationForHeading = 0.01;  // metres

  // Splits the motion from `previous` to `current` (odometry frame).
  static OdometryDelta decompose(const world::Pose2& previous, const world::Pose2& current);

  // The motion `delta` with its noise standard deviations.
  OdometryMotion operator()(const OdometryDelta& delta) const;

 private:
  OdometryMotionParams params_;
};

}  // namespace localization
