// Calibration through OpenCV: a plain homography decomposed in closed form,
// and cv::calibrateCamera on the one planar view, started from it.
#include <Eigen/SVD>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <optional>

#include "calibration_internal.h"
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
  return finish(CalibrationMethod::kHomography, k, pose, pairs, {{"homography", rms}});
}

CalibrationResult calibrate_opencv(const std::vector<CalibrationPair>& pairs, int width, int height,
                                   const CalibrationOptions& options) {
  // Near a squarely faced plane, distortion can leave the homography without a
  // focal length, or fake or hide a tilt: calibrateCamera, which models k1,
  // starts from a nominal 60 deg lens then, and the tilt is checked on its result.
  const double nominal_f = 0.5 * width / std::tan(M_PI / 6.0);
  CalibrationOptions guess_options = options;
  guess_options.min_tilt_rad = 0.0;
  const HomographyCamera h = homography_camera(pairs, width, height, guess_options, nominal_f);
  const CameraIntrinsics guess = centred_intrinsics(width, height, h.pose.f);
  std::vector<CalibrationStage> stages{
      {"homography",
       reprojection_rms_px(PinholeCamera(guess, pose_from_plane(h.pose.rotation, h.pose.translation, h.plane.origin)),
                           pairs)}};

  std::vector<std::vector<cv::Point3f>> object(1);
  std::vector<std::vector<cv::Point2f>> image(1);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    object[0].emplace_back(h.plane.xy[i].x(), h.plane.xy[i].y(), 0.0f);
    image[0].emplace_back(pairs[i].pixel.x(), pairs[i].pixel.y());
  }
  // One plane: the principal point and aspect ratio cannot be told apart from
  // the pose, so they stay as guessed; Brown's k1 (and k2) only, as ours.
  int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_PRINCIPAL_POINT | cv::CALIB_FIX_ASPECT_RATIO |
              cv::CALIB_ZERO_TANGENT_DIST | cv::CALIB_FIX_K3;
  if (!options.estimate_k2) flags |= cv::CALIB_FIX_K2;
  if (options.fixed_focal_px) flags |= cv::CALIB_FIX_FOCAL_LENGTH;
  cv::Mat camera_matrix = (cv::Mat_<double>(3, 3) << guess.fx, 0, guess.cx, 0, guess.fy, guess.cy, 0, 0, 1);
  cv::Mat distortion = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::calibrateCamera(object, image, cv::Size(width, height), camera_matrix, distortion, rvecs, tvecs, flags,
                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, DBL_EPSILON));
  } catch (const cv::Exception& e) {
    throw CalibrationError(std::string("calibrateCamera failed: ") + e.what());
  }

  CameraIntrinsics k = centred_intrinsics(width, height, camera_matrix.at<double>(0, 0));
  k.fy = camera_matrix.at<double>(1, 1);
  k.k1 = distortion.at<double>(0);
  k.k2 = distortion.at<double>(1);
  cv::Matx33d r;
  cv::Rodrigues(rvecs[0], r);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) rotation(i, j) = r(i, j);
  check_tilt(plane_tilt_rad(rotation), options);
  const Eigen::Vector3d t(tvecs[0].at<double>(0), tvecs[0].at<double>(1), tvecs[0].at<double>(2));
  const CameraPose pose = pose_from_plane(rotation, t, h.plane.origin);
  CalibrationResult result = finish(CalibrationMethod::kOpenCv, k, pose, pairs, std::move(stages));
  result.stages.push_back({"calibrateCamera", result.reprojection_rms_px});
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
