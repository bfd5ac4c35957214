// Joint refinement with Ceres and the lens-model choice (calibration_refine.h).
#include "calibration_refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <glog/logging.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "calibration_internal.h"

namespace cameras::calibration_detail {
namespace {

// Parameter blocks, one per quantity so each can be held on its own.
struct Blocks {
  double fx, fy, centre[2], k1, k2, rotation[3], txy[2], tz;
};

// One pair: q = R0 (X - o), the world point turned into the start camera's
// axes about the pairs' centroid o; the camera is x = exp(w) q + t.
struct PairResidual {
  Eigen::Vector3d q;
  Eigen::Vector2d pixel;
  bool square;

  template <class T>
  bool operator()(const T* fx, const T* fy, const T* centre, const T* k1, const T* k2, const T* w, const T* txy,
                  const T* tz, T* r) const {
    const T q_t[3] = {T(q.x()), T(q.y()), T(q.z())};
    T x[3];
    ceres::AngleAxisRotatePoint(w, q_t, x);
    x[0] += txy[0];
    x[1] += txy[1];
    x[2] += tz[0];
    if (!(x[2] > T(1e-6))) return false;  // behind the camera: the step is refused
    const T xn = x[0] / x[2], yn = x[1] / x[2];
    const T r2 = xn * xn + yn * yn;
    const T s = T(1.0) + r2 * (k1[0] + r2 * k2[0]);
    r[0] = fx[0] * s * xn + centre[0] - T(pixel.x());
    r[1] = (square ? fx[0] : fy[0]) * s * yn + centre[1] - T(pixel.y());
    return true;
  }
};

Eigen::Vector3d centroid(const std::vector<CalibrationPair>& pairs) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : pairs) sum += p.world;
  return sum / static_cast<double>(pairs.size());
}

Eigen::Matrix3d rotation_of(const double* w) {
  const Eigen::Vector3d v(w[0], w[1], w[2]);
  const double angle = v.norm();
  return angle == 0.0 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

// Camera centre in the world from the rotation delta and translation.
Eigen::Vector3d position_of(const Eigen::Matrix3d& r0, const Eigen::Vector3d& origin, const double* w,
                            const double* txy, double tz) {
  const Eigen::Matrix3d r = rotation_of(w) * r0;  // camera_from_world
  return origin - r.transpose() * Eigen::Vector3d(txy[0], txy[1], tz);
}

}  // namespace

Refined refine(const std::vector<CalibrationPair>& pairs, const CameraIntrinsics& start, const CameraPose& start_pose,
               const RefineSettings& s) {
  const Eigen::Vector3d origin = centroid(pairs);
  const Eigen::Matrix3d r0 = start_pose.world_from_camera.transpose();
  const Eigen::Vector3d t0 = r0 * (origin - start_pose.position);
  const bool square = !s.separate_fy;
  Blocks b{start.fx, square ? start.fx : start.fy, {start.cx, start.cy}, start.k1, s.model.k2 ? start.k2 : 0.0,
           {0.0, 0.0, 0.0}, {t0.x(), t0.y()}, t0.z()};

  ceres::Problem problem;
  ceres::LossFunction* loss = new ceres::HuberLoss(s.loss_scale_px);  // shared: the problem deletes it once
  for (const auto& p : pairs) {
    auto* cost = new ceres::AutoDiffCostFunction<PairResidual, 2, 1, 1, 2, 1, 1, 3, 2, 1>(
        new PairResidual{r0 * (p.world - origin), p.pixel, square});
    problem.AddResidualBlock(cost, loss, &b.fx, &b.fy, b.centre, &b.k1, &b.k2, b.rotation, b.txy, &b.tz);
  }
  if (!s.focal) problem.SetParameterBlockConstant(&b.fx);
  if (square || !s.focal) problem.SetParameterBlockConstant(&b.fy);
  if (!s.model.principal_point) problem.SetParameterBlockConstant(b.centre);
  if (!s.model.k2) problem.SetParameterBlockConstant(&b.k2);
  if (!s.pose) {
    problem.SetParameterBlockConstant(b.rotation);
    problem.SetParameterBlockConstant(b.txy);
  }

  Refined out;
  out.intrinsics = start;
  out.pose = start_pose;
  // A pair behind the start camera: no step can be evaluated from there
  // (Ceres would say so on stderr); the start is the answer, for finish() to refuse.
  for (const auto& p : pairs)
    if (!(start_pose.to_camera(p.world).z() > 1e-6)) return out;

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  out.intrinsics.fx = b.fx;
  out.intrinsics.fy = square ? b.fx : b.fy;
  out.intrinsics.cx = b.centre[0];
  out.intrinsics.cy = b.centre[1];
  out.intrinsics.k1 = b.k1;
  out.intrinsics.k2 = b.k2;
  out.pose.world_from_camera = (rotation_of(b.rotation) * r0).transpose();
  out.pose.position = position_of(r0, origin, b.rotation, b.txy, b.tz);
  if (!s.covariance) return out;

  // Ceres reports a near-singular covariance (a long lens, a term the data
  // cannot show) through glog on stderr; here that is an answer (no
  // sigmas), so glog keeps quiet but for fatal errors (nothing else logs).
  static const bool quiet = [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    return true;
  }();
  (void)quiet;
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;  // small and may be nearly singular (a long lens)
  co.num_threads = 1;
  ceres::Covariance covariance(co);
  std::vector<const double*> blocks{&b.fx, &b.fy, b.centre, &b.k1, &b.k2, b.rotation, b.txy, &b.tz};
  std::vector<std::pair<const double*, const double*>> wanted;
  for (const double* x : blocks)
    for (const double* y : blocks)
      if (!problem.IsParameterBlockConstant(const_cast<double*>(x)) &&
          !problem.IsParameterBlockConstant(const_cast<double*>(y)))
        wanted.emplace_back(x, y);
  if (!covariance.Compute(wanted, &problem)) return out;
  // Ambient layout: fx fy cx cy k1 k2 w0 w1 w2 tx ty tz (constant blocks: zero).
  const int sizes[] = {1, 1, 2, 1, 1, 3, 2, 1};
  Eigen::Matrix<double, 12, 12> c = Eigen::Matrix<double, 12, 12>::Zero();
  int row = 0;
  for (int i = 0; i < 8; ++i) {
    int col = 0;
    for (int j = 0; j < 8; ++j) {
      if (!problem.IsParameterBlockConstant(const_cast<double*>(blocks[i])) &&
          !problem.IsParameterBlockConstant(const_cast<double*>(blocks[j]))) {
        Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(sizes[i], sizes[j]);
        covariance.GetCovarianceBlock(blocks[i], blocks[j], m.data());
        c.block(row, col, sizes[i], sizes[j]) = m;
      }
      col += sizes[j];
    }
    row += sizes[i];
  }
  // Ceres's covariance is (J^T J)^-1 for unit residual variance: scale by the
  // residuals' own, every residual counted squared. Huber's rho would count a
  // heavy tail (a detector's occasional pixel off) linearly and give sigmas
  // several times too small; this errs the other way.
  const std::vector<double> e2 = squared_errors(out.intrinsics, out.pose, pairs);
  double sum = 0.0;
  for (double e : e2) sum += e;
  const int free_parameters = problem.NumParameters() - [&] {
    int held = 0;
    for (int i = 0; i < 8; ++i) held += problem.IsParameterBlockConstant(const_cast<double*>(blocks[i])) ? sizes[i] : 0;
    return held;
  }();
  const double dof = 2.0 * static_cast<double>(pairs.size()) - free_parameters;
  if (!(dof > 0.0)) return out;
  const double variance = sum / dof;
  c *= variance;

  // Position = o - (exp(w) R0)^T t: its covariance through central differences
  // of that map in (w, t) (6 columns; exact to O(h^2)).
  Eigen::Matrix<double, 3, 6> jac;
  for (int k = 0; k < 6; ++k) {
    double w[3] = {b.rotation[0], b.rotation[1], b.rotation[2]}, txy[2] = {b.txy[0], b.txy[1]};
    double w2[3] = {w[0], w[1], w[2]}, txy2[2] = {txy[0], txy[1]};
    double tz = b.tz, tz2 = b.tz;
    const double h = k < 3 ? 1e-7 : 1e-7 * std::max(1.0, std::abs(t0.norm()));
    if (k < 3) w[k] += h, w2[k] -= h;
    else if (k < 5) txy[k - 3] += h, txy2[k - 3] -= h;
    else tz += h, tz2 -= h;
    jac.col(k) = (position_of(r0, origin, w, txy, tz) - position_of(r0, origin, w2, txy2, tz2)) / (2.0 * h);
  }
  const Eigen::Matrix3d position_cov = jac * c.bottomRightCorner<6, 6>() * jac.transpose();
  CalibrationSigmas sg;
  sg.fx = std::sqrt(c(0, 0));
  sg.fy = square ? sg.fx : std::sqrt(c(1, 1));
  sg.cx = std::sqrt(c(2, 2));
  sg.cy = std::sqrt(c(3, 3));
  sg.k1 = std::sqrt(c(4, 4));
  sg.k2 = std::sqrt(c(5, 5));
  // w is a rotation of the camera's axes; to first order about the start,
  // which is within a fraction of a degree of the end.
  sg.rotation = c.block<3, 3>(6, 6).diagonal().cwiseSqrt();
  sg.position = position_cov.diagonal().cwiseMax(0.0).cwiseSqrt();
  sg.pixel_noise_px = std::sqrt(variance);
  sg.model = s.model.name();
  out.sigmas = sg;
  return out;
}

std::vector<double> squared_errors(const CameraIntrinsics& k, const CameraPose& pose,
                                   const std::vector<CalibrationPair>& pairs) {
  std::vector<double> out;
  out.reserve(pairs.size());
  for (const auto& p : pairs) {
    const Eigen::Vector3d x = pose.to_camera(p.world);
    if (!(x.z() > 1e-6)) {
      out.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    const Eigen::Vector2d n = x.head<2>() / x.z();
    const double r2 = n.squaredNorm(), s = 1.0 + r2 * (k.k1 + r2 * k.k2);
    const Eigen::Vector2d px(k.fx * s * n.x() + k.cx, k.fy * s * n.y() + k.cy);
    out.push_back((px - p.pixel).squaredNorm());
  }
  return out;
}

double robust_noise_px(const CameraIntrinsics& k, const CameraPose& pose, const std::vector<CalibrationPair>& pairs) {
  std::vector<double> a;
  for (const auto& p : pairs) {
    const Eigen::Vector3d x = pose.to_camera(p.world);
    if (!(x.z() > 1e-6)) continue;
    const Eigen::Vector2d n = x.head<2>() / x.z();
    const double r2 = n.squaredNorm(), s = 1.0 + r2 * (k.k1 + r2 * k.k2);
    a.push_back(std::abs(k.fx * s * n.x() + k.cx - p.pixel.x()));
    a.push_back(std::abs(k.fy * s * n.y() + k.cy - p.pixel.y()));
  }
  if (a.empty()) return std::numeric_limits<double>::infinity();
  std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
  return 1.4826 * a[a.size() / 2];
}

double huber_scale_px(double noise_px) { return std::max(3.0 * noise_px, 1e-3); }

std::vector<double> heldout_squared_errors(const std::vector<CalibrationPair>& pairs, std::size_t folds,
                                           const ModelFitter& fit, const LensModel& model) {
  std::vector<double> out(pairs.size(), std::numeric_limits<double>::infinity());
  for (std::size_t f = 0; f < folds; ++f) {
    std::vector<CalibrationPair> train, test;
    std::vector<std::size_t> index;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (i % folds == f) test.push_back(pairs[i]), index.push_back(i);
      else train.push_back(pairs[i]);
    }
    if (test.empty()) continue;
    const auto camera = fit(train, model);
    if (!camera) continue;
    const std::vector<double> e = squared_errors(camera->first, camera->second, test);
    for (std::size_t j = 0; j < e.size(); ++j) out[index[j]] = e[j];
  }
  return out;
}

double rms_of(const std::vector<double>& squared_errors) {
  double sum = 0.0;
  for (double e : squared_errors) sum += e;
  return squared_errors.empty() ? 0.0 : std::sqrt(sum / squared_errors.size());
}

ModelSelection select_model(const std::vector<CalibrationPair>& pairs, std::size_t folds, const ModelFitter& fit,
                            bool principal_point) {
  ModelSelection sel;
  sel.folds = folds;
  std::vector<LensModel> models{{false, false}, {true, false}};
  if (principal_point) models.insert(models.end(), {{false, true}, {true, true}});
  std::vector<std::vector<double>> errors;
  std::size_t best = 0;
  for (const LensModel& m : models) {
    errors.push_back(heldout_squared_errors(pairs, folds, fit, m));
    sel.candidates.push_back({m, rms_of(errors.back())});
    if (sel.candidates.back().heldout_rms_px < sel.candidates[best].heldout_rms_px) best = sel.candidates.size() - 1;
  }
  // The paired difference to the best, pair by pair, and its standard error.
  const std::size_t n = pairs.size();
  double excess = 0.0, excess_se = 0.0;
  for (std::size_t c = 0; c < sel.candidates.size(); ++c) {
    double mean = 0.0, sq = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = errors[c][i] - errors[best][i];
      mean += d;
      sq += d * d;
    }
    mean /= n;
    const double se = n > 1 ? std::sqrt(std::max(0.0, sq / n - mean * mean) / (n - 1)) : 0.0;
    if (std::isfinite(mean) && mean <= 2.0 * se) {
      sel.chosen = c, excess = mean, excess_se = se;
      break;
    }
  }
  char line[400];
  int used = std::snprintf(line, sizeof line, "held-out RMS over %zu folds:", folds);
  for (std::size_t c = 0; c < sel.candidates.size() && used < static_cast<int>(sizeof line); ++c)
    used += std::snprintf(line + used, sizeof line - used, "%s %s %.4f px", c ? "," : "",
                          sel.candidates[c].model.name().c_str(), sel.candidates[c].heldout_rms_px);
  std::string reason = line;
  const LensModel& chosen = sel.candidates[sel.chosen].model;
  if (sel.chosen == best) {
    reason += "; " + chosen.name() + " is the lowest";
  } else {
    std::snprintf(line, sizeof line, "; %s has fewer parameters and is within 2 standard errors of %s (%.3g +- %.3g px^2)",
                  chosen.name().c_str(), sel.candidates[best].model.name().c_str(), excess, excess_se);
    reason += line;
  }
  if (!principal_point)
    reason += "; principal point held at the image centre: with fy apart from fx one plane cannot tell both";
  else if (!chosen.principal_point)
    reason += "; principal point held at the image centre: freeing it does not lower the held-out error (the "
              "view cannot tell it from the pose)";
  sel.reason = reason;
  return sel;
}

}  // namespace cameras::calibration_detail
