#pragma once
// Calibrating a fixed camera from (world point, pixel) pairs on one plane: the
// robot drives its marker through the camera's view in the plane z = h (h
// known, the marker's height) and each detection pairs the marker's true
// centre with the pixel where it was seen.
//
// Three methods, all returning a PinholeCamera (square pixels unless asked,
// Brown radial k1 [, k2] as camera_model.h):
// - Tsai's coplanar calibration (R. Tsai, "A versatile camera calibration
//   technique...", IEEE J. Robotics and Automation 3(4), 1987, section IV),
//   then a joint refinement of every parameter with Ceres (robust loss,
//   covariance), the lens model chosen by held-out error;
// - OpenCV's calibrateCamera on the one planar view, started from Tsai's
//   linear stage, with the same lens model;
// - a plain homography decomposed in closed form (no distortion, centre fixed).
//
// One plane cannot separate the focal length from the distance when the
// plane faces the camera squarely (a ceiling camera looking straight down):
// below min_tilt_rad the calibration needs fixed_focal_px.

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <limits>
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

// One standard deviation of each parameter of the joint refinement (zero:
// held fixed; NaN: not known): ceres::Covariance of the robust fit, scaled by
// the residuals' variance (pixel_noise_px squared), as OpenCV's
// calibrateCameraExtended.
struct CalibrationSigmas {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  double k1 = 0, k2 = 0;                  // on normalized coordinates
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // metres, world frame axes
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();  // radians, about the camera's x, y, z axes
  double pixel_noise_px = 0;  // the residuals' standard deviation per axis
  // The lens model they are of: Tsai reports the full model's (k1 k2,
  // principal point) where it has them, whatever the choice held, so a term
  // the data cannot show still counts in f and the pose.
  std::string model;
};

// The lens model the joint refinement estimates, beside f and the pose.
struct LensModel {
  bool k2 = false;               // k1 always
  bool principal_point = false;  // free; else held at the image centre
  std::string name() const;      // "k1", "k1 k2", "k1, principal point", "k1 k2, principal point"
};

// The models tried and the held-out error that chose one: each fitted on
// all pairs but one fold (pairs i % folds), scored on that fold.
struct ModelSelection {
  struct Candidate {
    LensModel model;
    double heldout_rms_px = 0;  // over every pair, each scored by the fit without its fold
  };
  std::vector<Candidate> candidates;  // fewest parameters first
  std::size_t chosen = 0;             // index into candidates
  std::size_t folds = 0;
  std::string reason;                 // one line: why this one (the numbers that decided it)
};

struct CalibrationResult {
  CalibrationMethod method;
  PinholeCamera camera;            // width/height as given; full intrinsics and pose
  std::size_t pairs = 0;           // pairs used
  double reprojection_rms_px = 0;  // over the pairs used, pixels
  std::vector<CalibrationStage> stages;
  LensModel model;                          // what was estimated
  std::optional<ModelSelection> selection;  // how the model was chosen (when it was)
  std::optional<CalibrationSigmas> sigmas;  // none: not computed, or the covariance is singular
  // Cross-validated RMS (pixels) of the method with its model, over the same
  // folds as the selection: the figure methods are compared on. NaN: not run.
  double heldout_rms_px = std::numeric_limits<double>::quiet_NaN();
};

// Degenerate input or a failed calibration, in one line ("12 pairs; at least 20 needed").
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationOptions {
  std::size_t min_pairs = 20;
  // Extent of the pairs across their main axis as a share of the extent
  // along it: below it the pairs lie on a line and the rotation about it is
  // unknown. A share, not metres: a 0.18 m target seen from close by is as
  // good as a room's floor seen from afar.
  double min_spread_ratio = 0.02;
  double max_height_spread_m = 0.001;  // metres: pairs further apart in z are not on one plane
  // The lens model: chosen from the data by held-out error (k1 or k1 k2,
  // principal point at the centre or free) unless select_model is false;
  // then estimate_k2 and free_principal_point say it.
  bool select_model = true;
  bool estimate_k2 = false;
  bool free_principal_point = false;
  // fx and fy estimated apart (non-square pixels); else fx = fy. One plane
  // cannot tell the aspect and the principal point apart: with it, the
  // principal point stays at the centre.
  bool separate_fy = false;
  std::size_t folds = 5;     // cross-validation folds for the selection and the held-out figure
  bool covariance = true;    // standard deviations (CalibrationResult::sigmas)
  // The robot's marker is below every camera, so a camera under the plane is
  // a wrong solution; anyone's pairs (a target in its own frame) may have the
  // camera on either side.
  bool camera_above_plane = true;
  // Angle between the marker plane and the image plane below which one plane
  // cannot tell the focal length from the distance (zero when looking
  // straight down at it). Radians.
  double min_tilt_rad = 5.0 * M_PI / 180.0;
  // Known focal length (pixels, e.g. from the lens's field of view): held
  // fixed instead of estimated; then any tilt will do.
  std::optional<double> fixed_focal_px;
};

// Throws CalibrationError when the pairs cannot calibrate a camera: none, too
// few, not finite, not on one horizontal plane, or on a line (the message
// gives the extent found in both directions and what is needed).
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
