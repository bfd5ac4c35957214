// Calibration through OpenCV: a plain homography decomposed in closed form,
// and cv::calibrateCamera on the one planar view, started from Tsai's
// closed-form stages with the lens model ours chooses (so the two sides
// estimate the same parameters and differ only in the solver).
#include <Eigen/SVD>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <limits>
#include <optional>

#include "calibration_internal.h"
#include "calibration_refine.h"
#include "cameras/calibration.h"

namespace cameras {

namespace {

using namespace calibration_detail;

struct PlanePose {
  Eigen::Matrix3d rotation;     // camera_from_plane
  Eigen::Vector3d translation;  // metres, camera frame
  double f = 0.0;               // pixels
};

// The homography taking plane coordinates (x, y, 1) to pixel offsets from the
// principal point (homogeneous), by cv::findHomography on all points (method
// 0: least squares, no RANSAC). OpenCV works in float here (~1e-7 relative).
Eigen::Matrix3d centred_homography(const PlanePoints& plane, const std::vector<CalibrationPair>& pairs,
                                   const Eigen::Vector2d& centre) {
  std::vector<cv::Point2d> from, to;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    from.emplace_back(plane.xy[i].x(), plane.xy[i].y());
    to.emplace_back(pairs[i].pixel.x() - centre.x(), pairs[i].pixel.y() - centre.y());
  }
  const cv::Mat h = cv::findHomography(from, to, 0);
  if (h.empty()) throw CalibrationError("findHomography found no homography");
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = h.at<double>(r, c);
  return out;
}

// H ~ diag(f, f, 1) [r1 r2 t] (principal point at the origin, square pixels).
// fallback_f: the focal length to use when the closed form has none.
PlanePose decompose_homography(const Eigen::Matrix3d& h, const CalibrationOptions& options,
                               std::optional<double> fallback_f) {
  // The top-left 2x2 is f times that of the rotation, whose singular values
  // are 1 and cos(tilt): the tilt before f is known.
  const Eigen::Vector2d s = Eigen::JacobiSVD<Eigen::Matrix2d>(h.topLeftCorner<2, 2>()).singularValues();
  check_tilt(std::acos(std::min(1.0, s(1) / s(0))), options);
  PlanePose pose;
  if (options.fixed_focal_px) {
    pose.f = *options.fixed_focal_px;
  } else {
    // Zhang (2000), section 3.1, with omega = diag(1/f^2, 1/f^2, 1): r1 . r2 = 0
    // and |r1| = |r2| give a_k / f^2 + b_k = 0; least squares in 1/f^2.
    const double a1 = h(0, 0) * h(0, 1) + h(1, 0) * h(1, 1), b1 = h(2, 0) * h(2, 1);
    const double a2 = h(0, 0) * h(0, 0) + h(1, 0) * h(1, 0) - h(0, 1) * h(0, 1) - h(1, 1) * h(1, 1);
    const double b2 = h(2, 0) * h(2, 0) - h(2, 1) * h(2, 1);
    const double inverse_f2 = -(a1 * b1 + a2 * b2) / (a1 * a1 + a2 * a2);
    if (!(inverse_f2 > 0.0) && fallback_f) {
      pose.f = *fallback_f;
    } else if (!(inverse_f2 > 0.0)) {
      char message[128];
      std::snprintf(message, sizeof message, "the homography gives no focal length (1/f^2 = %g)", inverse_f2);
      throw CalibrationError(message);
    } else {
      pose.f = 1.0 / std::sqrt(inverse_f2);
    }
  }
  Eigen::Matrix3d g = h;
  g.topRows<2>() /= pose.f;
  // Scale so the rotation's columns are unit; sign so the plane origin (the
  // pairs' centroid) is in front of the camera.
  double scale = 2.0 / (g.col(0).norm() + g.col(1).norm());
  if (g(2, 2) * scale < 0.0) scale = -scale;
  Eigen::Matrix3d rotation;
  rotation.col(0) = scale * g.col(0);
  rotation.col(1) = scale * g.col(1);
  rotation.col(2) = rotation.col(0).cross(rotation.col(1));
  pose.rotation = nearest_rotation(rotation);
  pose.translation = scale * g.col(2);
  return pose;
}

CameraIntrinsics centred_intrinsics(int width, int height, double f) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = f;
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

struct HomographyCamera {
  PlanePoints plane;
  PlanePose pose;
};

HomographyCamera homography_camera(const std::vector<CalibrationPair>& pairs, int width, int height,
                                   const CalibrationOptions& options, std::optional<double> fallback_f) {
  check_pairs(pairs, options);
  const Eigen::Vector2d centre(0.5 * (width - 1), 0.5 * (height - 1));
  // Plane coordinates about the centroid: world x may be 20 m.
  PlanePoints plane = plane_points(pairs, centroid_xy(pairs));
  const PlanePose pose = decompose_homography(centred_homography(plane, pairs, centre), options, fallback_f);
  return {std::move(plane), pose};
}

}  // namespace

CalibrationResult calibrate_homography(const std::vector<CalibrationPair>& pairs, int width, int height,
                                       const CalibrationOptions& options) {
  const HomographyCamera h = homography_camera(pairs, width, height, options, std::nullopt);
  const CameraIntrinsics k = centred_intrinsics(width, height, h.pose.f);
  const CameraPose pose = pose_from_plane(h.pose.rotation, h.pose.translation, h.plane.origin);
  const double rms = reprojection_rms_px(PinholeCamera(k, pose), pairs);
  return finish(CalibrationMethod::kHomography, k, pose, pairs, {{"homography", rms}}, options);
}

namespace {

struct OpenCvFit {
  CameraIntrinsics intrinsics;
  CameraPose pose;
  std::optional<CalibrationSigmas> sigmas;
};

// calibrateCamera on `pairs` from `start` (intrinsics and distortion as the
// guess; OpenCV finds the pose from them), estimating what `model` frees.
std::optional<OpenCvFit> opencv_fit(const std::vector<CalibrationPair>& pairs, const CameraIntrinsics& start,
                                    const LensModel& model, const CalibrationOptions& options) {
  const PlanePoints plane = plane_points(pairs, centroid_xy(pairs));
  std::vector<std::vector<cv::Point3f>> object(1);
  std::vector<std::vector<cv::Point2f>> image(1);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    object[0].emplace_back(plane.xy[i].x(), plane.xy[i].y(), 0.0f);
    image[0].emplace_back(pairs[i].pixel.x(), pairs[i].pixel.y());
  }
  int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  if (!model.principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  if (!model.k2) flags |= cv::CALIB_FIX_K2;
  if (!options.separate_fy) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.fixed_focal_px) flags |= cv::CALIB_FIX_FOCAL_LENGTH;
  cv::Mat camera_matrix = (cv::Mat_<double>(3, 3) << start.fx, 0, start.cx, 0, start.fy, start.cy, 0, 0, 1);
  cv::Mat distortion = cv::Mat::zeros(5, 1, CV_64F);
  distortion.at<double>(0) = start.k1;
  distortion.at<double>(1) = model.k2 ? start.k2 : 0.0;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat sd_intrinsics, sd_extrinsics, per_view;
  try {
    cv::calibrateCamera(object, image, cv::Size(start.width, start.height), camera_matrix, distortion, rvecs, tvecs,
                        sd_intrinsics, sd_extrinsics, per_view, flags,
                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 300, DBL_EPSILON));
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  OpenCvFit fit;
  fit.intrinsics = start;
  fit.intrinsics.fx = camera_matrix.at<double>(0, 0);
  fit.intrinsics.fy = camera_matrix.at<double>(1, 1);
  fit.intrinsics.cx = camera_matrix.at<double>(0, 2);
  fit.intrinsics.cy = camera_matrix.at<double>(1, 2);
  fit.intrinsics.k1 = distortion.at<double>(0);
  fit.intrinsics.k2 = distortion.at<double>(1);
  cv::Matx33d r;
  cv::Rodrigues(rvecs[0], r);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation(i, j) = r(i, j);
  const Eigen::Vector3d t(tvecs[0].at<double>(0), tvecs[0].at<double>(1), tvecs[0].at<double>(2));
  fit.pose = pose_from_plane(rotation, t, plane.origin);
  // OpenCV's own standard deviations (calibrateCameraExtended), intrinsics
  // only: its pose is an angle-axis and translation of another frame.
  if (sd_intrinsics.total() >= 6) {
    CalibrationSigmas sg;
    // With the aspect ratio fixed OpenCV frees fy and derives fx from it.
    sg.fy = sd_intrinsics.at<double>(1);
    sg.fx = options.separate_fy ? sd_intrinsics.at<double>(0) : sg.fy * fit.intrinsics.fx / fit.intrinsics.fy;
    sg.cx = sd_intrinsics.at<double>(2);
    sg.cy = sd_intrinsics.at<double>(3);
    sg.k1 = sd_intrinsics.at<double>(4);
    sg.k2 = sd_intrinsics.at<double>(5);
    sg.position.setConstant(std::numeric_limits<double>::quiet_NaN());
    sg.rotation.setConstant(std::numeric_limits<double>::quiet_NaN());
    sg.pixel_noise_px = std::sqrt(0.5) * reprojection_rms_px(PinholeCamera(fit.intrinsics, fit.pose), pairs);
    sg.model = model.name();
    fit.sigmas = sg;
  }
  return fit;
}

}  // namespace

CalibrationResult calibrate_opencv(const std::vector<CalibrationPair>& pairs, int width, int height,
                                   const CalibrationOptions& options) {
  // Tsai's closed-form stages (f, and k1 with the pose held): distortion is
  // in the guess, so the refinement does not start 20% low in f as from the
  // plain homography; and the same lens model as ours.
  const TsaiStart start = tsai_start(pairs, width, height, options);
  const TsaiModel chosen = tsai_model(pairs, start, options);
  std::vector<CalibrationStage> stages{
      {"tsai closed form", rms_of(squared_errors(start.intrinsics, start.pose, pairs))}};
  const auto fit = opencv_fit(pairs, start.intrinsics, chosen.model, options);
  if (!fit) throw CalibrationError("calibrateCamera failed on the pairs");
  check_tilt(plane_tilt_rad(fit->pose.world_from_camera.transpose()), options);
  CalibrationResult result = finish(CalibrationMethod::kOpenCv, fit->intrinsics, fit->pose, pairs, std::move(stages), options);
  result.stages.push_back({"calibrateCamera", result.reprojection_rms_px});
  result.model = chosen.model;
  result.sigmas = fit->sigmas;
  const ModelFitter fitter = [&](const std::vector<CalibrationPair>& train, const LensModel& model) {
    const auto f = opencv_fit(train, start.intrinsics, model, options);
    return f ? std::optional<std::pair<CameraIntrinsics, CameraPose>>({f->intrinsics, f->pose}) : std::nullopt;
  };
  result.heldout_rms_px = rms_of(heldout_squared_errors(pairs, options.folds, fitter, chosen.model));
  return result;
}

std::vector<CalibrationPair> consistent_pairs(const std::vector<CalibrationPair>& pairs, double max_error_px) {
  if (pairs.size() < 4) return pairs;
  std::vector<cv::Point2d> from, to;
  for (const auto& p : pairs) {
    from.emplace_back(p.world.x(), p.world.y());
    to.emplace_back(p.pixel.x(), p.pixel.y());
  }
  std::vector<unsigned char> inlier;
  const cv::Mat h = cv::findHomography(from, to, cv::RANSAC, max_error_px, inlier, 2000, 0.999);
  if (h.empty()) return pairs;
  std::vector<CalibrationPair> out;
  for (std::size_t i = 0; i < pairs.size(); ++i)
    if (inlier[i]) out.push_back(pairs[i]);
  return out;
}

}  // namespace cameras
