#pragma once
// The joint refinement of a camera on its pairs (Ceres: automatic
// derivatives, Huber loss, covariance) and the choice of the lens model by
// held-out error, shared by the methods (calibration_tsai.cpp,
// calibration_opencv.cpp). Deterministic: one thread, fixed options.

#include <functional>
#include <optional>
#include <vector>

#include "cameras/calibration.h"

namespace cameras::calibration_detail {

struct RefineSettings {
  LensModel model;
  bool focal = true;         // false: fx (and fy) held at the start's (a known focal length)
  bool separate_fy = false;  // fy apart from fx
  // false: the rotation and the camera-frame x, y translation held, so the
  // camera moves along its optical axis only (Tsai's stage 3).
  bool pose = true;
  double loss_scale_px = 1.0;  // Huber: residuals beyond it count linearly
  bool covariance = false;
};

struct Refined {
  CameraIntrinsics intrinsics;
  CameraPose pose;
  std::optional<CalibrationSigmas> sigmas;  // covariance asked and not singular
};

// Minimises the robust reprojection error from (start, start_pose). The
// principal point is held where the start has it unless the model frees it.
Refined refine(const std::vector<CalibrationPair>& pairs, const CameraIntrinsics& start, const CameraPose& start_pose,
               const RefineSettings& settings);

// Squared pixel error of each pair (u and v summed) by the model's own
// projection; infinity where a point is behind the camera.
std::vector<double> squared_errors(const CameraIntrinsics& k, const CameraPose& pose,
                                   const std::vector<CalibrationPair>& pairs);
// Per-axis pixel noise, robust to gross errors: 1.4826 x the median absolute
// residual component (the standard deviation for Gaussian noise).
double robust_noise_px(const CameraIntrinsics& k, const CameraPose& pose, const std::vector<CalibrationPair>& pairs);
// Huber's scale for that noise: 3 sigma keeps 99.7% of good residuals
// quadratic (so the covariance is the least-squares one); floored at 1e-3 px
// so exact data does not make the loss an L1 norm.
double huber_scale_px(double noise_px);

// A method's fit of a lens model on some pairs, or nothing when it fails.
using ModelFitter = std::function<std::optional<std::pair<CameraIntrinsics, CameraPose>>(
    const std::vector<CalibrationPair>& train, const LensModel& model)>;

// Squared error of each pair under the fit made without its fold (pairs with
// index i % folds == fold form a fold); infinity where a fit failed.
std::vector<double> heldout_squared_errors(const std::vector<CalibrationPair>& pairs, std::size_t folds,
                                           const ModelFitter& fit, const LensModel& model);
double rms_of(const std::vector<double>& squared_errors);

// Tries k1, k1 k2, and each with the principal point free when
// `principal_point` (fewest parameters first) and keeps the one with the
// fewest parameters whose held-out squared error is within two paired
// standard errors of the lowest: a richer model must earn its parameters on
// pairs it was not fitted to.
ModelSelection select_model(const std::vector<CalibrationPair>& pairs, std::size_t folds, const ModelFitter& fit,
                            bool principal_point = true);

}  // namespace cameras::calibration_detail
