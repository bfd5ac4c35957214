#pragma once
// The camera non-detection model (negative detections): cameras that are
// on processed frames captured at one stamp and none found the robot; every
// particle's weight is multiplied by the product of their rasters' miss
// factors (visibility_raster.h) at its position then, one lookup per
// particle and camera.

#include <cstddef>
#include <vector>

#include "world/visibility_raster.h"
#include "world/pose2.h"

namespace localization {

class Belief;

// The measurement: the cameras' rasters and the frames' capture stamp.
struct CameraNonDetection {
  double stamp = 0.0;  // seconds
  const std::vector<const world::VisibilityRaster*>& rasters;
};

class CameraNonDetectionModel {
 public:
  using Measurement = CameraNonDetection;
  // Weighs `belief` at each particle moved by `motion` (the odometry from
  // the last update to the stamp). Every factor is >= min_miss_factor > 0:
  // no collapse, and the marginal is the sum of the linear weights times the
  // factors (no exp, no log_sum_exp). Returns the cameras weighed by.
  std::size_t weigh(Belief& belief, const world::Pose2& motion, const CameraNonDetection& frames);
  // Camera frames weighed by.
  std::size_t count() const { return count_; }

 private:
  std::size_t count_ = 0;
};

}  // namespace localization
