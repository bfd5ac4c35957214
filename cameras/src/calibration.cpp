#include "cameras/calibration.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cassert>
#include <cstdio>
#include <limits>

#include "calibration_internal.h"

namespace cameras {

namespace {

template <class... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, pattern, args...);
  return buffer;
}

}  // namespace

std::string method_name(CalibrationMethod method) {
  switch (method) {
    case CalibrationMethod::kTsai: return "tsai";
    case CalibrationMethod::kOpenCv: return "opencv";
    case CalibrationMethod::kHomography: return "homography";
  }
  return "?";
}

std::optional<CalibrationMethod> parse_method(const std::string& name) {
  for (CalibrationMethod m : {CalibrationMethod::kTsai, CalibrationMethod::kOpenCv, CalibrationMethod::kHomography})
    if (method_name(m) == name) return m;
  return std::nullopt;
}

std::string LensModel::name() const {
  return std::string(k2 ? "k1 k2" : "k1") + (principal_point ? ", principal point" : "");
}

void check_pairs(const std::vector<CalibrationPair>& pairs, const CalibrationOptions& options) {
  // Fewer than 6 pairs (12 values) leave Tsai's up to 9 unknowns barely
  // determined and radial alignment's 5 without a check.
  if (options.min_pairs < 6)
    throw CalibrationError(format("min_pairs %zu is below 6, the fewest that determine a camera", options.min_pairs));
  if (options.fixed_focal_px && !(*options.fixed_focal_px > 0.0))
    throw CalibrationError(format("fixed_focal_px %g is not a positive focal length", *options.fixed_focal_px));
  if (options.folds < 2 || options.folds > options.min_pairs)
    throw CalibrationError(format("folds %zu: expected 2 to min_pairs (%zu)", options.folds, options.min_pairs));
  if (pairs.empty()) throw CalibrationError("no pairs: the camera never saw the robot");
  if (pairs.size() < options.min_pairs)
    throw CalibrationError(format("%zu pairs; at least %zu needed", pairs.size(), options.min_pairs));
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!pairs[i].world.allFinite() || !pairs[i].pixel.allFinite())
      throw CalibrationError(format("pair %zu is not finite", i));
    z_lo = std::min(z_lo, pairs[i].world.z());
    z_hi = std::max(z_hi, pairs[i].world.z());
  }
  if (z_hi - z_lo > options.max_height_spread_m)
    throw CalibrationError(
        format("pairs are not coplanar (z spans %.3f m; at most %.3f m)", z_hi - z_lo, options.max_height_spread_m));
  // Extents along the major and minor principal axes of the pairs' xy.
  const Eigen::Vector2d mean = calibration_detail::centroid_xy(pairs);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : pairs) {
    const Eigen::Vector2d d = p.world.head<2>() - mean;
    scatter += d * d.transpose();
  }
  const Eigen::Matrix2d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors();
  double extent[2];
  for (int a = 0; a < 2; ++a) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : pairs) {
      const double s = axes.col(a).dot(p.world.head<2>() - mean);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    extent[a] = hi - lo;
  }
  // extent[1] is along the main axis, extent[0] across it.
  if (!(extent[1] > 0.0))
    throw CalibrationError(format("the %zu pairs are all at one point on the plane", pairs.size()));
  if (extent[0] < options.min_spread_ratio * extent[1])
    throw CalibrationError(format("the pairs lie on a line: %.3g m along it, %.3g m across it; at least %.3g m "
                                  "across (%.0f%% of the length) is needed to tell the rotation about it",
                                  extent[1], extent[0], options.min_spread_ratio * extent[1],
                                  100.0 * options.min_spread_ratio));
}

CalibrationResult calibrate(CalibrationMethod method, const std::vector<CalibrationPair>& pairs, int width, int height,
                            const CalibrationOptions& options) {
  switch (method) {
    case CalibrationMethod::kTsai: return calibrate_tsai(pairs, width, height, options);
    case CalibrationMethod::kOpenCv: return calibrate_opencv(pairs, width, height, options);
    case CalibrationMethod::kHomography: return calibrate_homography(pairs, width, height, options);
  }
  throw CalibrationError("unknown calibration method");
}

CalibrationResult calibrate_robust(CalibrationMethod method, const std::vector<CalibrationPair>& pairs, int width,
                                   int height, const CalibrationOptions& options, double max_error_px,
                                   std::size_t* dropped) {
  check_pairs(pairs, options);
  const CalibrationResult first =
      calibrate(method, consistent_pairs(pairs, 2.0 * max_error_px), width, height, options);
  std::vector<CalibrationPair> agreeing;
  for (const auto& p : pairs) {
    const auto px = first.camera.project(p.world);
    if (px && (*px - p.pixel).norm() <= max_error_px) agreeing.push_back(p);
  }
  if (dropped) *dropped = pairs.size() - agreeing.size();
  return calibrate(method, agreeing, width, height, options);
}

double reprojection_rms_px(const PinholeCamera& camera, const std::vector<CalibrationPair>& pairs) {
  if (pairs.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& p : pairs) {
    const auto px = camera.project(p.world);
    if (!px) return std::numeric_limits<double>::infinity();
    sum += (*px - p.pixel).squaredNorm();
  }
  return std::sqrt(sum / pairs.size());
}

double floor_rms_m(const PinholeCamera& calibrated, const PinholeCamera& truth, const FloorRegion& region,
                   double plane_height, double step) {
  assert(step > 0.0);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& ring : region.outer)
    for (const auto& v : ring) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  double sum = 0.0;
  std::size_t count = 0;
  for (double x = lo.x() + 0.5 * step; x < hi.x(); x += step)
    for (double y = lo.y() + 0.5 * step; y < hi.y(); y += step) {
      const Eigen::Vector2d p(x, y);
      if (!region.contains(p)) continue;
      const auto px = truth.project({x, y, plane_height});
      if (!px || !truth.in_image(*px)) continue;
      const auto back = calibrated.back_project_to_plane(*px, plane_height);
      if (!back) return std::numeric_limits<double>::infinity();
      sum += (back->head<2>() - p).squaredNorm();
      ++count;
    }
  return count == 0 ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(sum / count);
}

namespace calibration_detail {

double mean_height(const std::vector<CalibrationPair>& pairs) {
  double sum = 0.0;
  for (const auto& p : pairs) sum += p.world.z();
  return sum / pairs.size();
}

Eigen::Vector2d centroid_xy(const std::vector<CalibrationPair>& pairs) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& p : pairs) sum += p.world.head<2>();
  return sum / pairs.size();
}

PlanePoints plane_points(const std::vector<CalibrationPair>& pairs, const Eigen::Vector2d& origin_xy) {
  PlanePoints plane{{origin_xy.x(), origin_xy.y(), mean_height(pairs)}, {}};
  plane.xy.reserve(pairs.size());
  for (const auto& p : pairs) plane.xy.push_back(p.world.head<2>() - origin_xy);
  return plane;
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * fix * svd.matrixV().transpose();
}

double plane_tilt_rad(const Eigen::Matrix3d& camera_from_plane) {
  // Row 2 is the optical axis in plane coordinates; its z the cosine of the tilt.
  return std::acos(std::min(1.0, std::abs(camera_from_plane(2, 2))));
}

void check_tilt(double tilt_rad, const CalibrationOptions& options) {
  if (options.fixed_focal_px || tilt_rad >= options.min_tilt_rad) return;
  throw CalibrationError(
      format("the marker plane is nearly parallel to the image (tilt %.1f deg; at least %.1f deg): one plane cannot "
             "tell the focal length from the distance, give fixed_focal_px",
             tilt_rad * 180.0 / M_PI, options.min_tilt_rad * 180.0 / M_PI));
}

CameraPose pose_from_plane(const Eigen::Matrix3d& camera_from_plane, const Eigen::Vector3d& t,
                           const Eigen::Vector3d& origin) {
  // Plane axes are world axes, so camera_from_plane is also camera_from_world.
  CameraPose pose;
  pose.world_from_camera = camera_from_plane.transpose();
  pose.position = origin - pose.world_from_camera * t;
  return pose;
}

CalibrationResult finish(CalibrationMethod method, const CameraIntrinsics& intrinsics, const CameraPose& pose,
                         const std::vector<CalibrationPair>& pairs, std::vector<CalibrationStage> stages,
                         const CalibrationOptions& options) {
  const std::string name = method_name(method);
  const bool finite = std::isfinite(intrinsics.fx) && std::isfinite(intrinsics.fy) && std::isfinite(intrinsics.k1) &&
                      std::isfinite(intrinsics.k2) && pose.position.allFinite() && pose.world_from_camera.allFinite();
  if (!finite || intrinsics.fx <= 0.0 || intrinsics.fy <= 0.0)
    throw CalibrationError(format("%s calibration failed: focal length %g px", name.c_str(), intrinsics.fx));
  const double plane = mean_height(pairs);
  if (options.camera_above_plane && pose.position.z() <= plane)
    throw CalibrationError(format("%s calibration put the camera below the marker plane (z %.3f m, plane %.3f m)",
                                  name.c_str(), pose.position.z(), plane));
  const PinholeCamera camera(intrinsics, pose);
  std::size_t unseen = 0;
  for (const auto& p : pairs) unseen += camera.project(p.world) ? 0 : 1;
  if (unseen > 0)
    throw CalibrationError(
        format("%s calibration gave a camera that cannot project %zu of %zu pairs (behind it or "
               "past the lens's fold-back)",
               name.c_str(), unseen, pairs.size()));
  return {method,   camera,       pairs.size(), reprojection_rms_px(camera, pairs), std::move(stages),
          LensModel{}, std::nullopt, std::nullopt, std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace calibration_detail
}  // namespace cameras
