#pragma once
// The joint detection model (the paper's 3.2.3): where the robot is, given
// where a calibrated camera put its marker. A 2D Gaussian on (x, y) around
// the detected point on the marker plane; the heading stays uniform (a camera
// cannot tell it). Learned from detections with a known robot position by
// maximum likelihood, in one of two forms:
//   gaussian:  error ~ N(mean, covariance), the same everywhere (the paper's
//              model; it found zero mean, uncorrelated, about 15 cm);
//   projected: error ~ N(0, s_px^2 J J^T + s_floor^2 I), J = d(x, y)/d(u, v)
//              at the detection's pixel (floor_detection.h): pixel noise
//              through the calibrated camera, so far from the camera or at a
//              grazing angle the error grows, plus an isotropic floor term
//              for what is not pixel noise (the reference pose's own error).
// fit_detection_models fits both on one set and scores both on held-out
// detections (mean log-likelihood per detection); the better one is chosen.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "cameras/camera_model.h"

namespace cameras {

// One detection with the robot's position known at its stamp.
struct DetectionSample {
  Eigen::Vector2d detected = Eigen::Vector2d::Zero();   // back-projected marker centre, world frame, metres
  Eigen::Vector2d reference = Eigen::Vector2d::Zero();  // where the robot was, metres
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();   // d(x, y) / d(u, v) at the pixel, metres per pixel
};

// The sample for a marker seen at `pixel` through `camera` (on the plane
// z = plane_height) while the robot was at `reference`; nothing when the
// pixel's ray misses the plane.
std::optional<DetectionSample> make_detection_sample(const PinholeCamera& camera, const Eigen::Vector2d& pixel,
                                                     double plane_height, const Eigen::Vector2d& reference);

struct Gaussian2 {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();             // metres, world frame
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // m^2
};

// Holds the parameters of both forms; `kind` says which one is used.
struct DetectionModel {
  enum class Kind { kGaussian, kProjected };
  Kind kind = Kind::kProjected;
  // gaussian: the error's (detected - reference) mean and covariance.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();                // metres
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity() * 0.0225;  // m^2 (15 cm, the paper's)
  // projected: pixel noise per image axis and the isotropic floor term.
  double pixel_sigma_px = 0.5;  // pixels
  double floor_sigma_m = 0.0;   // metres

  // The error's distribution for a detection with this Jacobian (metres per
  // pixel); the robot's position is then N(detected - mean, covariance).
  Gaussian2 error(const Eigen::Matrix2d& jacobian) const;
  // log N(sample.detected - sample.reference; error(sample.jacobian)).
  double log_likelihood(const DetectionSample& sample) const;
};

std::string kind_name(DetectionModel::Kind kind);  // "gaussian", "projected"
std::optional<DetectionModel::Kind> parse_kind(const std::string& name);

// Maximum-likelihood fits. Need at least 3 samples (throws std::invalid_argument).
DetectionModel fit_gaussian_model(const std::vector<DetectionSample>& samples);
DetectionModel fit_projected_model(const std::vector<DetectionSample>& samples);

double mean_log_likelihood(const DetectionModel& model, const std::vector<DetectionSample>& samples);

struct DetectionModelFit {
  DetectionModel gaussian, projected;  // each fitted on all the samples
  double heldout_gaussian = 0.0, heldout_projected = 0.0;  // mean log-likelihood per held-out detection
  std::size_t training = 0, heldout = 0;                   // samples in each part
  const DetectionModel& best() const { return heldout_projected >= heldout_gaussian ? projected : gaussian; }
};

// Splits `samples` (in time order) into alternating blocks of block_size
// consecutive samples, fits both models on the even blocks and scores them on
// the odd ones (consecutive frames are strongly correlated, so single
// alternate samples would not be held out in any useful sense); then fits
// both again on all the samples, for the parameters a run uses. Needs at
// least 2 blocks with 3 samples each (throws std::invalid_argument).
DetectionModelFit fit_detection_models(const std::vector<DetectionSample>& samples, std::size_t block_size = 20);

}  // namespace cameras
