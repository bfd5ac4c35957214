#pragma once
// A small dense Levenberg-Marquardt (Marquardt's diagonal scaling) with a
// central-difference Jacobian, for the calibration's few-parameter
// refinements. Deterministic: no randomness, fixed step rules.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace cameras::calibration_detail {

struct LmOptions {
  int max_iterations = 200;
  // Stop when an accepted step lowers the cost by less than this fraction.
  double relative_decrease = 1e-15;
};

struct LmResult {
  Eigen::VectorXd params;
  double cost = 0.0;  // sum of squared residuals at params
  int iterations = 0;
};

// Minimises |residuals(x)|^2 from x0. `residuals` maps Eigen::VectorXd to
// Eigen::VectorXd of a fixed size; a non-finite residual (e.g. a point
// behind the camera) rejects the step that led there.
template <class Residuals>
LmResult levenberg_marquardt(const Residuals& residuals, Eigen::VectorXd x0, const LmOptions& options = {}) {
  const auto cost_of = [](const Eigen::VectorXd& r) {
    const double c = r.squaredNorm();
    return std::isfinite(c) ? c : std::numeric_limits<double>::infinity();
  };
  LmResult result{std::move(x0), 0.0, 0};
  Eigen::VectorXd r = residuals(result.params);
  result.cost = cost_of(r);
  const Eigen::Index n = result.params.size();
  double lambda = 1e-3;
  for (; result.iterations < options.max_iterations && result.cost > 0.0; ++result.iterations) {
    // Central differences: O(h^2) truncation, h relative to the parameter's size.
    Eigen::MatrixXd jacobian(r.size(), n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(result.params[j]));
      Eigen::VectorXd plus = result.params, minus = result.params;
      plus[j] += h;
      minus[j] -= h;
      jacobian.col(j) = (residuals(plus) - residuals(minus)) / (2.0 * h);
    }
    if (!jacobian.allFinite()) break;
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd gradient = jacobian.transpose() * r;
    const double diagonal_floor = 1e-12 * std::max(1e-300, normal.diagonal().maxCoeff());
    bool accepted = false;
    double decrease = 0.0;
    for (int attempt = 0; attempt < 30 && !accepted; ++attempt) {
      Eigen::MatrixXd damped = normal;
      for (Eigen::Index j = 0; j < n; ++j) damped(j, j) += lambda * std::max(normal(j, j), diagonal_floor);
      const Eigen::VectorXd step = damped.ldlt().solve(-gradient);
      const Eigen::VectorXd candidate = result.params + step;
      const Eigen::VectorXd r_candidate = residuals(candidate);
      const double cost = cost_of(r_candidate);
      if (step.allFinite() && cost < result.cost) {
        decrease = result.cost - cost;
        result.params = candidate;
        result.cost = cost;
        r = r_candidate;
        lambda = std::max(lambda * 0.1, 1e-12);
        accepted = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted || decrease <= options.relative_decrease * (result.cost + decrease)) break;
  }
  return result;
}

}  // namespace cameras::calibration_detail
