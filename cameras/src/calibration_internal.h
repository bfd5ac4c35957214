#pragma once
// Helpers shared by the calibration methods (calibration_*.cpp): plane
// coordinates, pose conversion and the checks every result passes.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration_refine.h"
#include "cameras/calibration.h"

namespace cameras::calibration_detail {

// The pairs in a frame on their plane: origin on the plane (world frame),
// axes parallel to world x and y, so plane point p is world origin + (p, 0).
struct PlanePoints {
  Eigen::Vector3d origin;
  std::vector<Eigen::Vector2d> xy;  // metres, one per pair
};
double mean_height(const std::vector<CalibrationPair>& pairs);
Eigen::Vector2d centroid_xy(const std::vector<CalibrationPair>& pairs);
PlanePoints plane_points(const std::vector<CalibrationPair>& pairs, const Eigen::Vector2d& origin_xy);

// The rotation nearest to m in the Frobenius norm (SVD), determinant +1.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);
// Angle between the plane and the image plane, from the rotation taking plane
// coordinates (z up) to camera coordinates: zero when the optical axis is
// perpendicular to the plane.
double plane_tilt_rad(const Eigen::Matrix3d& camera_from_plane);
// Throws CalibrationError when the tilt is too small to tell f from the
// distance and no focal length is given.
void check_tilt(double tilt_rad, const CalibrationOptions& options);

// The pose of a camera with x_camera = camera_from_plane (p, 0) + t for plane point p.
CameraPose pose_from_plane(const Eigen::Matrix3d& camera_from_plane, const Eigen::Vector3d& t,
                           const Eigen::Vector3d& origin);

// The result of a method, or CalibrationError when the camera is invalid,
// not above the plane (where options ask it) or does not see every pair in front of it.
CalibrationResult finish(CalibrationMethod method, const CameraIntrinsics& intrinsics, const CameraPose& pose,
                         const std::vector<CalibrationPair>& pairs, std::vector<CalibrationStage> stages,
                         const CalibrationOptions& options);

// Tsai's closed-form stages and the f, Tz, k1 refinement after them (the
// principal point at the image centre), in world terms: where the joint
// refinement starts (calibration_tsai.cpp). check_pairs first.
struct TsaiStart {
  CameraIntrinsics linear;   // f of the linear stage, no distortion
  CameraPose linear_pose;    // radial alignment's rotation, Tx, Ty; the linear Tz
  CameraIntrinsics intrinsics;  // after f, Tz, k1
  CameraPose pose;
  std::vector<CalibrationStage> stages;  // radial alignment, f Tz, f Tz k1
};
TsaiStart tsai_start(const std::vector<CalibrationPair>& pairs, int width, int height,
                     const CalibrationOptions& options);

// The lens model for the joint refinement from Tsai's start (chosen by
// held-out error unless options say it) and the settings it is fitted with.
struct TsaiModel {
  LensModel model;
  std::optional<ModelSelection> selection;
  double heldout_rms_px = 0;
  RefineSettings settings;
};
TsaiModel tsai_model(const std::vector<CalibrationPair>& pairs, const TsaiStart& start,
                     const CalibrationOptions& options);

}  // namespace cameras::calibration_detail
