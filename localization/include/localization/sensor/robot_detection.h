#pragma once
// The robot-robot detection model in the filter: another robot of the team
// saw this one (or this one saw it), and every particle's weight is
// multiplied by the TeamDensity at the particle's pose at the capture stamp
// (team_density.h: eq. 8 with the other robot's belief in place of a fixed
// camera's certain one).

#include <cstddef>
#include <memory>
#include <vector>

#include "localization/sensor/team_density.h"
#include "world/pose2.h"

namespace localization {

class Belief;

// The measurement: the other robot's belief through the observation, and the capture stamp.
struct RobotDetection {
  double stamp = 0.0;  // seconds, capture time
  std::shared_ptr<const TeamDensity> density;
};

class RobotDetectionModel {
 public:
  using Measurement = RobotDetection;
  // Weighs `belief` by the density at each particle moved by `motion` (the
  // odometry from the last update to the capture stamp). Returns
  // P(inlier | belief) = 1 - eps * outlier density / p(detection | belief),
  // 0 on a collapse. Throws std::invalid_argument without a density.
  double weigh(Belief& belief, const world::Pose2& motion, const RobotDetection& detection);
  // Detections weighed by (collapses not counted).
  std::size_t count() const { return count_; }

 private:
  std::vector<double> log_likelihoods_;  // scratch, one per particle
  std::size_t count_ = 0;
};

}  // namespace localization
