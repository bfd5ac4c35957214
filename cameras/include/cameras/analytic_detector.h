#pragma once
// The fast path for large sweeps (scenario `detector: analytic`): instead of
// rendering and detecting, project the true marker centre with the true
// camera and add seeded Gaussian pixel noise. It "sees" the marker when the
// centre is in the image, the line of sight past the static world is clear,
// at least min_visible_fraction of the outline's sample points fall in the
// image, and the outline's bounding box has a largest side of at least
// min_size_px. These approximate, and are not, the conditions the rendered
// detector is specified for (visible marker area, and a size that is not the
// equivalent diameter reported in size_px). Moving obstacles are not considered.

#include <cstdint>
#include <optional>
#include <random>

#include "cameras/camera_model.h"
#include "cameras/marker_detector.h"
#include "cameras/scene.h"
#include "cameras/visibility.h"
#include "world/geometry.h"

namespace cameras {

struct AnalyticDetectorParams {
  double pixel_noise_stddev = 0.3;    // pixels, per image axis, added to the true centre
  double min_size_px = 8.0;           // the marker's projected extent (largest side of its bounding box)
  double min_visible_fraction = 0.8;  // of the outline's points inside the image
};

// The equivalent diameter (2 sqrt(area / pi), pixels) of the marker of a
// robot at `pose` in `camera`'s image (its projected outline, inside the image
// or not); nothing when part of it is behind the camera. The detector's
// measured figures hold from 8 px (cameras/README.md).
std::optional<double> marker_diameter_px(const PinholeCamera& camera, const RobotAppearance& robot,
                                         const world::Pose2& pose);

class AnalyticDetector {
 public:
  AnalyticDetector(const world::WorldGeometry& world, const RobotAppearance& robot,
                   const AnalyticDetectorParams& params, std::uint64_t seed);

  // The noisy projected marker centre of a robot at `true_pose`, or nothing
  // when the camera would not see it. size_px is the equivalent diameter of
  // the projected outline; confidence is 1.
  std::optional<MarkerDetection> detect(const PinholeCamera& camera, const world::Pose2& true_pose);

 private:
  RobotAppearance robot_;
  AnalyticDetectorParams params_;
  LineOfSight sight_;
  std::mt19937_64 rng_;
};

}  // namespace cameras
