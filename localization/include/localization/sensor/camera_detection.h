#pragma once
// The camera detection model in the filter (the paper's eq. 7/8): a camera
// saw the robot, and every particle's weight is multiplied by the
// detection's likelihood (DetectionLikelihood, detection_model.h) at the
// particle's position at the capture stamp.

#include <cstddef>
#include <vector>

#include "localization/sensor/detection_model.h"
#include "world/pose2.h"

namespace localization {

class Belief;

// The measurement: a detection's likelihood and its capture stamp.
struct CameraDetection {
  double stamp = 0.0;  // seconds, capture time
  DetectionLikelihood likelihood;
};

class CameraDetectionModel {
 public:
  using Measurement = CameraDetection;
  // Weighs `belief` by the detection at each particle moved by `motion`
  // (the odometry from the last update to the capture stamp; only the
  // position matters, the heading is uniform). Returns P(inlier | belief)
  // = 1 - eps * outlier density / p(detection | belief), 0 on a collapse.
  double weigh(Belief& belief, const world::Pose2& motion, const CameraDetection& detection);
  // Detections weighed by (collapses not counted).
  std::size_t count() const { return count_; }

 private:
  std::vector<double> log_likelihoods_;  // scratch, one per particle
  std::size_t count_ = 0;
};

}  // namespace localization
