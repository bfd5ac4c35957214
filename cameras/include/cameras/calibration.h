#pragma once
// Calibrating a fixed camera from (world point, pixel) pairs on one plane: the
// robot drives its marker through the camera's view in the plane z = h (h
// known, the marker's height) and each detection pairs the marker's true
// centre with the pixel where it was seen.
//
// Three methods, all returning a PinholeCamera (principal point at the image
// centre, square pixels, Brown radial k1 [, k2] as camera_model.h):
// - Tsai's coplanar calibration (R. Tsai, "A versatile camera calibration
//   technique...", IEEE J. Robotics and Automation 3(4), 1987, section IV),
//   refined on our own distortion model;
// - OpenCV's calibrateCamera on the one planar view;
// - a plain homography decomposed in closed form (no distortion).
//
// One plane cannot separate the focal length from the distance when the
// plane faces the camera squarely (a ceiling camera looking straight down):
// below min_tilt_rad the calibration needs fixed_focal_px.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cameras/camera_model.h"
#include "cameras/visibility.h"

namespace cameras {

// One observation.
struct CalibrationPair {
  Eigen::Vector3d world;  // marker centre, world frame, metres (all pairs share one z: the marker plane)
  Eigen::Vector2d pixel;  // detected marker centre (u, v), pixels, camera_model.h's convention
};

enum class CalibrationMethod { kTsai, kOpenCv, kHomography };
std::string method_name(CalibrationMethod method);  // "tsai", "opencv", "homography"
std::optional<CalibrationMethod> parse_method(const std::string& name);

// A stage of a method and the figure it reached, for the report.
struct CalibrationStage {
  std::string name;
  // RMS pixel error over the pairs used. Tsai's "radial alignment" stage has
  // no focal length yet: its figure is the RMS distance of the pixels from
  // their radial lines (the part of the error no later f, Tz or k1 can remove).
  double reprojection_rms_px;
};

struct CalibrationResult {
  CalibrationMethod method;
  PinholeCamera camera;            // width/height as given; full intrinsics and pose
  std::size_t pairs = 0;           // pairs used
  double reprojection_rms_px = 0;  // over the pairs used, pixels
  std::vector<CalibrationStage> stages;
};

// Degenerate input or a failed calibration, in one line ("12 pairs; at least 20 needed").
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationOptions {
  std::size_t min_pairs = 20;
  // Extent of the pairs across their main axis (metres, on the plane): below
  // it the pairs lie on a line and the rotation about it is unknown.
  double min_spread_m = 0.2;
  double max_height_spread_m = 0.001;  // metres: pairs further apart in z are not on one plane
  bool estimate_k2 = false;            // k1 always; k2 only with many pairs near the image corners
  // Angle between the marker plane and the image plane below which one plane
  // cannot tell the focal length from the distance (zero when looking
  // straight down at it). Radians.
  double min_tilt_rad = 5.0 * M_PI / 180.0;
  // Known focal length (pixels, e.g. from the lens's field of view): held
  // fixed instead of estimated; then any tilt will do.
  std::optional<double> fixed_focal_px;
};

// Throws CalibrationError when the pairs cannot calibrate a camera: none, too
// few, not finite, not on one horizontal plane, or on a line.
void check_pairs(const std::vector<CalibrationPair>& pairs, const CalibrationOptions& options);

// Each calibrates a width x height camera from the pairs (check_pairs first)
// and throws CalibrationError when the input is degenerate or the result is
// not a camera above the plane that sees every pair in front of it.
CalibrationResult calibrate_tsai(const std::vector<CalibrationPair>& pairs, int width, int height,
                                 const CalibrationOptions& options = {});
CalibrationResult calibrate_opencv(const std::vector<CalibrationPair>& pairs, int width, int height,
                                   const CalibrationOptions& options = {});
CalibrationResult calibrate_homography(const std::vector<CalibrationPair>& pairs, int width, int height,
                                       const CalibrationOptions& options = {});
CalibrationResult calibrate(CalibrationMethod method, const std::vector<CalibrationPair>& pairs, int width, int height,
                            const CalibrationOptions& options = {});

// The pairs that agree with one plane-to-image homography to within
// max_error_px (OpenCV's RANSAC, deterministic): for pairs whose world points
// may hold gross errors (the robot's own estimate gone wrong for a while). A
// homography has no lens distortion, so the threshold must allow for it
// (a few pixels at the edges of a k1 = -0.05 lens). Fewer than 4 pairs, or no
// homography: the pairs as they are.
std::vector<CalibrationPair> consistent_pairs(const std::vector<CalibrationPair>& pairs, double max_error_px);

// calibrate() on the pairs that agree with each other, for pairs that may
// hold gross errors: consistent_pairs at 2 x max_error_px (loose: a
// homography cannot model the lens) finds them; the method's camera on the
// rest then re-admits every pair within max_error_px of it, and the method
// runs again on those. `dropped` (may be null) gets how many were left out.
CalibrationResult calibrate_robust(CalibrationMethod method, const std::vector<CalibrationPair>& pairs, int width,
                                   int height, const CalibrationOptions& options, double max_error_px,
                                   std::size_t* dropped);

// RMS distance (pixels) between each pair's pixel and where the camera
// projects its world point; infinity when a point does not project.
double reprojection_rms_px(const PinholeCamera& camera, const std::vector<CalibrationPair>& pairs);

// RMS distance (metres) on the plane z = plane_height between where `truth`
// and `calibrated` put the same pixel, over a grid (step metres) of the
// region's points whose true pixel is inside the image. Infinity when
// `calibrated` cannot back-project one of those pixels to the plane; NaN when
// no grid point qualifies.
double floor_rms_m(const PinholeCamera& calibrated, const PinholeCamera& truth, const FloorRegion& region,
                   double plane_height, double step = 0.05);

}  // namespace cameras
