#pragma once
// The odometry check (OdometryCheckParams, issue 16): when a scan does not
// support the reported motion (or the odometry went back on itself), the
// laser's own motion (a scan-to-map search around the estimate before the
// motion) is weighed against the odometry's, and replaces it when it
// explains the scan as well as the recent scans were explained and far
// better than the odometry does (localization/README.md "Odometry that lies").

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "localization/config.h"
#include "localization/particles.h"
#include "localization/sensor/laser_model.h"
#include "world/measurements.h"
#include "world/random.h"

namespace localization {

class OcclusionRule;

class OdometryCheck {
 public:
  // The scan match's coarse grid steps (metres, radians).
  static constexpr double kMatchStepXy = 0.1;
  static constexpr double kMatchStepTheta = 0.05;

  // `seed`: the filter's; the check draws from an engine of its own, so a
  // check that changes nothing leaves the filter's draws as they were.
  OdometryCheck(const OdometryCheckParams& params, const OdometryMotionParams& motion, double max_spread,
                std::uint64_t seed);

  // The particles before this update's motion, what the check searches around.
  void remember(const ParticleSet& before_motion) { before_motion_ = before_motion; }
  // The recent per-beam log marginal: the moving average (rate 0.1) of the
  // updates since the particles were drawn; nothing before the first.
  const std::optional<double>& recent() const { return recent_; }
  void record(double log_per_beam);
  // Carries the recent level to another field's scale (TrackingFieldChoice).
  void shift_recent(double shift) {
    if (recent_) *recent_ += shift;
  }
  void restart() { recent_.reset(); }

  // What replaces the moved particles when the laser's motion is taken:
  // its samples, their log-likelihoods by the scan, joint and marginal.
  struct Replacement {
    ParticleSet particles;
    std::vector<double> log_likelihoods, joint;
    double log_marginal = 0.0;
  };
  // `moved`: the particles after the odometry's motion (`joint`, log_marginal:
  // theirs); `injected`: the uniform samples at their end; path_xy,
  // path_theta: the odometry's path since the last update (the search
  // window); `occlusion`: the rule that classified this scan, or none.
  std::optional<Replacement> check(LaserModel& laser, const LaserReading& reading, Field field,
                                   const world::LaserScan& scan, bool reversed, const ParticleSet& moved,
                                   std::size_t injected, const std::vector<double>& joint, double log_marginal,
                                   double path_xy, double path_theta, const OcclusionRule* occlusion);

  // The pose near `centre` (within radius_xy metres, radius_theta radians)
  // whose scan log-likelihood is largest: a coarse grid, refined twice.
  static world::Pose2 match_scan(LaserModel& laser, const LaserReading& reading, Field field, const world::Pose2& centre,
                                 double radius_xy, double radius_theta);

  std::size_t check_count() const { return checks_; }
  std::size_t rejection_count() const { return rejections_; }

 private:
  OdometryCheckParams params_;
  OdometryMotionParams motion_;
  double max_spread_;  // MclConfig::tempering_min_spread: one compact hypothesis
  world::Mt19937_64 rng_;
  ParticleSet before_motion_;
  std::optional<double> recent_;
  std::size_t checks_ = 0, rejections_ = 0;
};

}  // namespace localization
