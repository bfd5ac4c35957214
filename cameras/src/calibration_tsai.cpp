// Tsai's coplanar calibration (R. Tsai, IEEE J. Robotics and Automation 3(4),
// 1987, section IV): radial alignment for the rotation and Tx, Ty, a linear
// f, Tz, then nonlinear refinement (calibration_refine.h: Ceres, the lens
// model chosen by held-out error). The nonlinear stages use OUR distortion
// model (PinholeCamera's Brown k1, k2 on normalized coordinates), not Tsai's
// (which distorts sensor coordinates the other way round), so the result
// plugs into PinholeCamera directly. Radial alignment is exact for it too:
// radial distortion about the principal point keeps a pixel on its radial line;
// it assumes the principal point at the image centre, which the last stage frees.
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "calibration_internal.h"
#include "cameras/calibration.h"
#include "calibration_refine.h"

namespace cameras {

namespace {

using namespace calibration_detail;

// The pairs as Tsai sees them: plane coordinates and pixel offsets from the
// principal point, in a camera frame that may be turned a quarter about the
// optical axis (see calibrate_tsai).
struct TsaiProblem {
  std::vector<Eigen::Vector2d> plane;    // metres
  std::vector<Eigen::Vector2d> offsets;  // pixels
};

struct TsaiCamera {
  Eigen::Matrix3d rotation;  // camera_from_plane
  Eigen::Vector3d translation;
  double f = 0.0, k1 = 0.0, k2 = 0.0;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d to_camera(const TsaiCamera& cam, const Eigen::Vector2d& p) {
  return cam.rotation.leftCols<2>() * p + cam.translation;
}

// RMS distance of the offsets from the half-lines from the principal point
// towards (x_c, y_c): no f, Tz or k1 can move a pixel off that line.
double radial_alignment_rms_px(const TsaiProblem& problem, const TsaiCamera& cam) {
  double sum = 0.0;
  for (std::size_t i = 0; i < problem.plane.size(); ++i) {
    const Eigen::Vector2d dir = to_camera(cam, problem.plane[i]).head<2>().normalized();
    const Eigen::Vector2d& d = problem.offsets[i];
    const double across = d.x() * dir.y() - d.y() * dir.x();
    sum += d.dot(dir) >= 0.0 ? across * across : d.squaredNorm();
  }
  return std::sqrt(sum / problem.plane.size());
}

// Stage 1: rotation, Tx and Ty from x_d / y_d = x_c / y_c, linear in r1/Ty,
// r2/Ty, Tx/Ty, r4/Ty, r5/Ty. The plane origin must not lie near the camera's
// x-z plane (Ty ~ 0): the caller puts it at pair `origin`, whose pixel is far
// from the centre in y.
TsaiCamera radial_alignment(const TsaiProblem& problem, std::size_t origin, double offset_scale) {
  const std::size_t n = problem.plane.size();
  Eigen::MatrixXd a(n, 5);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Offsets scaled to ~1 for conditioning: the equation is homogeneous in them.
    const double x = problem.offsets[i].x() * offset_scale, y = problem.offsets[i].y() * offset_scale;
    const Eigen::Vector2d& p = problem.plane[i];
    a.row(i) << y * p.x(), y * p.y(), y, -x * p.x(), -x * p.y();
    b(i) = x;
  }
  const Eigen::VectorXd u = a.colPivHouseholderQr().solve(b);  // r1/Ty, r2/Ty, Tx/Ty, r4/Ty, r5/Ty
  Eigen::Matrix2d c;
  c << u(0), u(1), u(3), u(4);
  // The top-left 2x2 of a rotation has singular values 1 and |r9|, so
  // |Ty| = 1 / sigma_max(C): Tsai's closed form, without its zero-row case.
  double ty = 1.0 / Eigen::JacobiSVD<Eigen::Matrix2d>(c).singularValues()(0);
  // The origin pair has x_c = Tx, y_c = Ty: Ty takes the sign of its y offset.
  if (problem.offsets[origin].y() < 0.0) ty = -ty;
  const double r1 = u(0) * ty, r2 = u(1) * ty, r4 = u(3) * ty, r5 = u(4) * ty;
  const double r3 = std::sqrt(std::max(0.0, 1.0 - r1 * r1 - r2 * r2));
  double r6 = std::sqrt(std::max(0.0, 1.0 - r4 * r4 - r5 * r5));
  if (r1 * r4 + r2 * r5 > 0.0) r6 = -r6;  // rows orthogonal: r3 r6 = -(r1 r4 + r2 r5)
  Eigen::Matrix3d rot;
  rot.row(0) << r1, r2, r3;
  rot.row(1) << r4, r5, r6;
  rot.row(2) = rot.row(0).cross(rot.row(1));
  return {nearest_rotation(rot), Eigen::Vector3d(u(2) * ty, ty, 0.0)};
}

// The other solution of radial alignment: r3, r6 (hence r7, r8) negated.
Eigen::Matrix3d flipped(Eigen::Matrix3d rot) {
  rot(0, 2) = -rot(0, 2);
  rot(1, 2) = -rot(1, 2);
  rot(2, 0) = -rot(2, 0);
  rot(2, 1) = -rot(2, 1);
  return rot;
}

// Stage 2: f and Tz by linear least squares ignoring distortion, from
// x_d (w + Tz) = f x_c with w = r7 x + r8 y, in x as well as y (Tsai uses y
// only) since the pixels are square.
// Returns the algebraic residual's norm.
double solve_f_tz(const TsaiProblem& problem, TsaiCamera& cam, const std::optional<double>& fixed_f) {
  const std::size_t n = problem.plane.size();
  Eigen::MatrixXd a(2 * n, 2);
  Eigen::VectorXd b(2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = to_camera(cam, problem.plane[i]);
    const double w = c.z() - cam.translation.z();
    for (int k = 0; k < 2; ++k) {
      a.row(2 * i + k) << c(k), -problem.offsets[i](k);
      b(2 * i + k) = w * problem.offsets[i](k);
    }
  }
  if (fixed_f) {
    const Eigen::VectorXd rhs = b - *fixed_f * a.col(0);
    cam.f = *fixed_f;
    cam.translation.z() = a.col(1).dot(rhs) / a.col(1).squaredNorm();
    return (rhs - cam.translation.z() * a.col(1)).norm();
  }
  const Eigen::Vector2d sol = a.colPivHouseholderQr().solve(b);
  cam.f = sol(0);
  cam.translation.z() = sol(1);
  return (a * sol - b).norm();
}

void choose_f_tz(const TsaiProblem& problem, TsaiCamera& cam, const std::optional<double>& fixed_f) {
  TsaiCamera other = cam;
  other.rotation = flipped(cam.rotation);
  if (!fixed_f) {
    // The flipped rotation negates w, hence f and Tz: keep the one with f > 0.
    solve_f_tz(problem, cam, fixed_f);
    if (cam.f < 0.0) cam = {other.rotation, {cam.translation.x(), cam.translation.y(), -cam.translation.z()}, -cam.f};
    return;
  }
  if (solve_f_tz(problem, other, fixed_f) < solve_f_tz(problem, cam, fixed_f)) cam = other;
}

}  // namespace

namespace calibration_detail {

TsaiStart tsai_start(const std::vector<CalibrationPair>& pairs, int width, int height,
                     const CalibrationOptions& options) {
  check_pairs(pairs, options);
  const Eigen::Vector2d centre(0.5 * (width - 1), 0.5 * (height - 1));
  // Plane origin at the pair farthest from the centre in x or y, so |Ty| (or
  // |Tx|) is large; when it is x, solve in a camera frame turned a quarter
  // about the optical axis (x' = y, y' = -x), where it is y'.
  std::size_t origin = 0;
  double farthest = -1.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const double d = (pairs[i].pixel - centre).cwiseAbs().maxCoeff();
    if (d > farthest) farthest = d, origin = i;
  }
  const Eigen::Vector2d origin_offset = pairs[origin].pixel - centre;
  const bool turned = std::abs(origin_offset.x()) > std::abs(origin_offset.y());
  Eigen::Matrix3d turn;  // camera' from camera
  turn << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  if (!turned) turn.setIdentity();

  const PlanePoints plane = plane_points(pairs, pairs[origin].world.head<2>());
  TsaiProblem problem{plane.xy, {}};
  for (const auto& p : pairs) problem.offsets.push_back(turn.topLeftCorner<2, 2>() * (p.pixel - centre));

  TsaiStart out;
  TsaiCamera cam = radial_alignment(problem, origin, 2.0 / width);
  out.stages.push_back({"radial alignment", radial_alignment_rms_px(problem, cam)});
  check_tilt(plane_tilt_rad(cam.rotation), options);
  choose_f_tz(problem, cam, options.fixed_focal_px);
  out.linear = CameraIntrinsics::from_hfov(width, height, M_PI / 2.0);
  out.linear.fx = out.linear.fy = cam.f;
  out.linear_pose = pose_from_plane(turn.transpose() * cam.rotation, turn.transpose() * cam.translation, plane.origin);
  out.stages.push_back({"f, Tz", rms_of(squared_errors(out.linear, out.linear_pose, pairs))});
  // Stage 3: f, Tz, k1 with radial alignment's rotation, Tx and Ty.
  RefineSettings s;
  s.focal = !options.fixed_focal_px;
  s.pose = false;
  s.loss_scale_px = huber_scale_px(robust_noise_px(out.linear, out.linear_pose, pairs));
  const Refined r = refine(pairs, out.linear, out.linear_pose, s);
  out.intrinsics = r.intrinsics;
  out.pose = r.pose;
  out.stages.push_back({"f, Tz, k1", rms_of(squared_errors(out.intrinsics, out.pose, pairs))});
  return out;
}

}  // namespace calibration_detail

namespace calibration_detail {

TsaiModel tsai_model(const std::vector<CalibrationPair>& pairs, const TsaiStart& start,
                     const CalibrationOptions& options) {
  TsaiModel out;
  out.settings.focal = !options.fixed_focal_px;
  out.settings.separate_fy = options.separate_fy;
  out.settings.loss_scale_px = huber_scale_px(robust_noise_px(start.intrinsics, start.pose, pairs));
  const ModelFitter fit = [&](const std::vector<CalibrationPair>& train, const LensModel& model) {
    RefineSettings s = out.settings;
    s.model = model;
    const Refined r = refine(train, start.intrinsics, start.pose, s);
    return std::optional<std::pair<CameraIntrinsics, CameraPose>>({r.intrinsics, r.pose});
  };
  out.model = {options.estimate_k2, options.free_principal_point};
  if (options.select_model) {
    // One plane gives two constraints on the intrinsics (Zhang 2000, 3.1): a
    // free aspect and a free principal point trade against the tilt and each other.
    out.selection = select_model(pairs, options.folds, fit, !options.separate_fy);
    out.model = out.selection->candidates[out.selection->chosen].model;
    out.heldout_rms_px = out.selection->candidates[out.selection->chosen].heldout_rms_px;
  } else {
    out.heldout_rms_px = rms_of(heldout_squared_errors(pairs, options.folds, fit, out.model));
  }
  out.settings.model = out.model;
  return out;
}

}  // namespace calibration_detail

CalibrationResult calibrate_tsai(const std::vector<CalibrationPair>& pairs, int width, int height,
                                 const CalibrationOptions& options) {
  TsaiStart start = tsai_start(pairs, width, height, options);
  // Stage 4: everything the lens model holds, jointly, with the pose.
  TsaiModel chosen = tsai_model(pairs, start, options);
  RefineSettings& s = chosen.settings;
  Refined r = refine(pairs, start.intrinsics, start.pose, s);
  // Again with Huber's scale from this fit's own residuals, now free of the
  // lens model's misfit, and the covariance.
  s.loss_scale_px = huber_scale_px(robust_noise_px(r.intrinsics, r.pose, pairs));
  s.covariance = options.covariance;
  r = refine(pairs, r.intrinsics, r.pose, s);
  start.stages.push_back({"all", rms_of(squared_errors(r.intrinsics, r.pose, pairs))});
  // The standard deviations of the full model (k2 and the principal point
  // free) where it has them: a term the choice held (the data could not show
  // it) still leaves its uncertainty in f and the pose.
  if (options.select_model && options.covariance && !options.separate_fy &&
      !(chosen.model.k2 && chosen.model.principal_point)) {
    RefineSettings full = s;
    full.model = {true, true};
    const Refined f = refine(pairs, r.intrinsics, r.pose, full);
    if (f.sigmas) r.sigmas = f.sigmas;
  }
  CalibrationResult result = finish(CalibrationMethod::kTsai, r.intrinsics, r.pose, pairs, std::move(start.stages), options);
  result.model = chosen.model;
  result.selection = std::move(chosen.selection);
  result.sigmas = r.sigmas;
  result.heldout_rms_px = chosen.heldout_rms_px;
  return result;
}

}  // namespace cameras
