#include "cameras/detection_model.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "cameras/floor_detection.h"

namespace cameras {
namespace {

double log_normal2(const Eigen::Vector2d& x, const Gaussian2& g) {
  const double det = g.covariance.determinant();
  if (!(det > 0.0)) return -std::numeric_limits<double>::infinity();
  const Eigen::Vector2d d = x - g.mean;
  return -0.5 * d.dot(g.covariance.inverse() * d) - 0.5 * std::log(det) - std::log(2.0 * M_PI);
}

void require(std::size_t n, std::size_t minimum, const char* what) {
  if (n < minimum)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(n) + " samples, at least " +
                                std::to_string(minimum) + " needed");
}

// Mean log-likelihood of the projected model at log sigmas (u, w).
double projected_score(const std::vector<DetectionSample>& samples, double log_pixel, double log_floor) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::kProjected;
  m.pixel_sigma_px = std::exp(log_pixel);
  m.floor_sigma_m = std::exp(log_floor);
  return mean_log_likelihood(m, samples);
}

}  // namespace

std::optional<DetectionSample> make_detection_sample(const PinholeCamera& camera, const Eigen::Vector2d& pixel,
                                                     double plane_height, const Eigen::Vector2d& reference) {
  const auto point = camera.back_project_to_plane(pixel, plane_height);
  const auto j = back_projection_jacobian(camera, pixel, plane_height);
  if (!point || !j) return std::nullopt;
  return DetectionSample{point->head<2>(), reference, *j};
}

Gaussian2 DetectionModel::error(const Eigen::Matrix2d& jacobian) const {
  if (kind == Kind::kGaussian) return {mean, covariance};
  Gaussian2 g;
  g.mean.setZero();
  g.covariance = pixel_sigma_px * pixel_sigma_px * jacobian * jacobian.transpose() +
                 floor_sigma_m * floor_sigma_m * Eigen::Matrix2d::Identity();
  return g;
}

double DetectionModel::log_likelihood(const DetectionSample& s) const {
  return log_normal2(s.detected - s.reference, error(s.jacobian));
}

std::string kind_name(DetectionModel::Kind kind) {
  return kind == DetectionModel::Kind::kGaussian ? "gaussian" : "projected";
}

std::optional<DetectionModel::Kind> parse_kind(const std::string& name) {
  if (name == "gaussian") return DetectionModel::Kind::kGaussian;
  if (name == "projected") return DetectionModel::Kind::kProjected;
  return std::nullopt;
}

double mean_log_likelihood(const DetectionModel& model, const std::vector<DetectionSample>& samples) {
  if (samples.empty()) return 0.0;
  double sum = 0.0;
  for (const auto& s : samples) sum += model.log_likelihood(s);
  return sum / static_cast<double>(samples.size());
}

DetectionModel fit_gaussian_model(const std::vector<DetectionSample>& samples) {
  require(samples.size(), 3, "gaussian detection model");
  DetectionModel m;
  m.kind = DetectionModel::Kind::kGaussian;
  m.mean.setZero();
  for (const auto& s : samples) m.mean += s.detected - s.reference;
  m.mean /= static_cast<double>(samples.size());
  m.covariance.setZero();
  for (const auto& s : samples) {
    const Eigen::Vector2d d = s.detected - s.reference - m.mean;
    m.covariance += d * d.transpose();
  }
  m.covariance /= static_cast<double>(samples.size());  // maximum likelihood: 1/N
  return m;
}

DetectionModel fit_projected_model(const std::vector<DetectionSample>& samples) {
  require(samples.size(), 3, "projected detection model");
  // Two parameters: a coarse grid over their logs (the likelihood can have a
  // ridge where one term explains the data alone), then a pattern search
  // with halving steps. Deterministic, and a few thousand evaluations.
  const double pixel_lo = std::log(1e-3), pixel_hi = std::log(50.0);  // pixels
  const double floor_lo = std::log(1e-5), floor_hi = std::log(2.0);   // metres
  const int n = 40;
  double best_u = pixel_lo, best_w = floor_lo, best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int k = 0; k <= n; ++k) {
      const double u = pixel_lo + (pixel_hi - pixel_lo) * i / n, w = floor_lo + (floor_hi - floor_lo) * k / n;
      const double score = projected_score(samples, u, w);
      if (score > best) best = score, best_u = u, best_w = w;
    }
  for (double step = (pixel_hi - pixel_lo) / n; step > 1e-7; step *= 0.5) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (const auto& [du, dw] : {std::pair{step, 0.0}, {-step, 0.0}, {0.0, step}, {0.0, -step}}) {
        const double u = std::clamp(best_u + du, pixel_lo, pixel_hi), w = std::clamp(best_w + dw, floor_lo, floor_hi);
        const double score = projected_score(samples, u, w);
        if (score > best + 1e-12) best = score, best_u = u, best_w = w, moved = true;
      }
    }
  }
  DetectionModel m;
  m.kind = DetectionModel::Kind::kProjected;
  m.pixel_sigma_px = std::exp(best_u);
  m.floor_sigma_m = std::exp(best_w);
  return m;
}

DetectionModelFit fit_detection_models(const std::vector<DetectionSample>& samples, std::size_t block_size) {
  if (block_size == 0) throw std::invalid_argument("detection model: block size must be positive");
  std::vector<DetectionSample> training, heldout;
  for (std::size_t i = 0; i < samples.size(); ++i) ((i / block_size) % 2 == 0 ? training : heldout).push_back(samples[i]);
  require(training.size(), 3, "detection model training part");
  require(heldout.size(), 3, "detection model held-out part");
  DetectionModelFit fit;
  fit.heldout_gaussian = mean_log_likelihood(fit_gaussian_model(training), heldout);
  fit.heldout_projected = mean_log_likelihood(fit_projected_model(training), heldout);
  // The form is chosen on held-out data; its parameters then use every sample.
  fit.gaussian = fit_gaussian_model(samples);
  fit.projected = fit_projected_model(samples);
  fit.training = training.size();
  fit.heldout = heldout.size();
  return fit;
}

}  // namespace cameras
