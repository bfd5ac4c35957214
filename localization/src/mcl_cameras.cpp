// The camera updates of Mcl (issue 13): positive detections, negative
// detections, both weighed at the particles' poses at the capture time.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "world/random.h"

#include "localization/mcl.h"

namespace localization {

namespace {
constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
}

std::optional<world::Pose2> Mcl::odometry_from_update_to(double stamp) const {
  if (odometry_history_.empty()) return odometry_since_update();
  const std::optional<world::Pose2> then = odometry_history_.at(stamp);
  if (!then) return std::nullopt;
  // particle_now = particle ⊕ (odom_update⁻¹ ⊕ odom_now) and
  // particle_then = particle_now ⊕ (odom_then⁻¹ ⊕ odom_now)⁻¹: the latest
  // reading cancels, leaving odom_update⁻¹ ⊕ odom_then (robot frame).
  return odometry_at_update_.between(*then);
}

void Mcl::update_heading_cache() {
  if (heading_cache_valid_ && cos_theta_.size() == particles_.size()) return;
  // The laser update's headings of these poses when it has them (summary_).
  const Headings& h = summary_.headings(particles_);
  cos_theta_.resize(particles_.size());
  sin_theta_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    cos_theta_[i] = static_cast<float>(h.cos[i]);
    sin_theta_[i] = static_cast<float>(h.sin[i]);
  }
  heading_cache_valid_ = true;
}

bool Mcl::apply_log_likelihood_at(double stamp, const std::function<double(const world::Pose2&)>& log_likelihood) {
  if (!initialized_) initialize_global();
  const std::optional<world::Pose2> offset = odometry_from_update_to(stamp);
  if (!offset) return false;
  log_likelihoods_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) log_likelihoods_[i] = log_likelihood(particles_.pose(i).compose(*offset));
  reweigh(log_likelihoods_);
  return true;
}

std::optional<double> Mcl::weigh_detection(const DetectionLikelihood& likelihood, double stamp) {
  if (!initialized_) initialize_global();
  const std::optional<world::Pose2> offset = odometry_from_update_to(stamp);
  if (!offset) return std::nullopt;
  // Only the position matters (heading uniform): particle ⊕ offset's translation.
  update_heading_cache();
  const double dx = offset->x, dy = offset->y;
  log_likelihoods_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i)
    log_likelihoods_[i] = likelihood.at(particles_.x[i] + cos_theta_[i] * dx - sin_theta_[i] * dy,
                                        particles_.y[i] + sin_theta_[i] * dx + cos_theta_[i] * dy);
  const double log_marginal = reweigh(log_likelihoods_);
  if (log_marginal == kMinusInf) return 0.0;
  ++detections_;
  // p(detection | belief) is the marginal; its outlier part is eps * density.
  return std::max(0.0, -std::expm1(likelihood.log_outlier() - log_marginal));
}

bool Mcl::apply_detection(const DetectionModel& model, const DetectionObservation& detection) {
  const DetectionLikelihood likelihood = model(detection);  // validates before anything changes
  return weigh_detection(likelihood, detection.stamp).has_value();
}

bool Mcl::apply_detection(const DetectionModel& model, const DetectionObservation& detection,
                          const DetectionResetting& resetting) {
  if (!(resetting.below > 0.0 && resetting.below <= 1.0) || !(resetting.share > 0.0 && resetting.share < 1.0))
    throw std::invalid_argument("Mcl: detection resetting needs below in (0, 1] and share in (0, 1)");
  const DetectionLikelihood likelihood = model(detection);
  const std::optional<double> inlier = weigh_detection(likelihood, detection.stamp);
  if (!inlier) return false;
  if (*inlier < resetting.below) reset_from_detection(detection, resetting.share, *odometry_from_update_to(detection.stamp));
  return true;
}

void Mcl::reset_from_detection(const DetectionObservation& detection, double share, const world::Pose2& offset) {
  const std::size_t n = particles_.size();
  if (n < 2) return;  // nothing to keep beside the draws
  const std::size_t count = std::min(n - 1, std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(share * n))));
  // The lightest particles (ties by index, so the choice is reproducible).
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto lighter = [this](std::size_t a, std::size_t b) {
    const double wa = particles_.log_weight[a], wb = particles_.log_weight[b];
    return wa < wb || (wa == wb && a < b);
  };
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), order.end(), lighter);
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count));
  // The weight that stays with the others, renormalised to 1 - share.
  std::vector<bool> replaced(n, false);
  for (std::size_t k = 0; k < count; ++k) replaced[order[k]] = true;
  std::vector<double> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (!replaced[i]) kept.push_back(particles_.log_weight[i]);
  const double log_kept = log_sum_exp(kept);
  const double keep_shift = std::log1p(-share) - log_kept;
  const double log_drawn = std::log(share / static_cast<double>(count));
  const Eigen::LLT<Eigen::Matrix2d> llt(detection.covariance);
  const Eigen::Matrix2d l = llt.matrixL();
  const world::Pose2 back = offset.inverse();  // from the capture stamp to the particles' frame
  for (std::size_t i = 0; i < n; ++i) {
    if (!replaced[i]) {
      // A belief with no weight left (kept all -inf) hands everything to the draws.
      particles_.log_weight[i] = std::isfinite(log_kept) ? particles_.log_weight[i] + keep_shift : kMinusInf;
      continue;
    }
    Eigen::Vector2d p = detection.position;
    // On free space: a robot is never inside a wall (a few tries, then the mean).
    for (int attempt = 0; attempt < 16; ++attempt) {
      const double n0 = world::standard_normal(rng_), n1 = world::standard_normal(rng_);
      const Eigen::Vector2d q = detection.position + l * Eigen::Vector2d(n0, n1);
      if (map_->is_free(q)) {
        p = q;
        break;
      }
    }
    const double theta = world::normalize_angle(-M_PI + 2.0 * M_PI * world::uniform01(rng_));
    const world::Pose2 now = world::Pose2{p.x(), p.y(), theta}.compose(back);
    particles_.x[i] = now.x;
    particles_.y[i] = now.y;
    particles_.theta[i] = world::normalize_angle(now.theta);
    particles_.log_weight[i] = std::isfinite(log_kept) ? log_drawn : -std::log(static_cast<double>(count));
  }
  heading_cache_valid_ = false;
  linear_weights_valid_ = false;
  weights_changed_ = true;
  collapsed_ = false;
  ++detection_resets_;
}

bool Mcl::apply_negative_detection(const VisibilityRaster& raster, double stamp) {
  return apply_negative_detections({&raster}, stamp);
}

bool Mcl::apply_negative_detections(const std::vector<const VisibilityRaster*>& rasters, double stamp) {
  if (!initialized_) initialize_global();
  const std::optional<world::Pose2> offset = odometry_from_update_to(stamp);
  if (!offset) return false;
  update_heading_cache();
  if (!linear_weights_valid_) {
    linear_weights_ = particles_.weights();
    linear_weights_valid_ = true;
  }
  // Every factor is >= min_miss_factor > 0: no collapse, and the marginal is
  // the sum of the linear weights times the factors (no exp, no log_sum_exp).
  const double dx = offset->x, dy = offset->y;
  double* lw = particles_.log_weight.data();
  double* w = linear_weights_.data();
  double total = 0.0;
  const double* px = particles_.x.data();
  const double* py = particles_.y.data();
  const float* c = cos_theta_.data();
  const float* s = sin_theta_.data();
  const std::size_t n = particles_.size();
  if (rasters.size() == 1) {
    const VisibilityRaster::Lookup view = rasters.front()->lookup();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t code = view.code_at(px[i] + c[i] * dx - s[i] * dy, py[i] + s[i] * dx + c[i] * dy);
      lw[i] += view.log_factors[code];
      w[i] *= view.factors[code];
      total += w[i];
    }
  } else {
    std::vector<VisibilityRaster::Lookup> views;
    for (const VisibilityRaster* r : rasters) views.push_back(r->lookup());
    for (std::size_t i = 0; i < n; ++i) {
      const double x = px[i] + c[i] * dx - s[i] * dy, y = py[i] + s[i] * dx + c[i] * dy;
      double factor = 1.0, log_factor = 0.0;
      for (const VisibilityRaster::Lookup& view : views) {
        const std::uint8_t code = view.code_at(x, y);
        factor *= view.factors[code];
        log_factor += view.log_factors[code];
      }
      lw[i] += log_factor;
      w[i] *= factor;
      total += w[i];
    }
  }
  const double log_total = std::log(total), inverse_total = 1.0 / total;
  for (std::size_t i = 0; i < n; ++i) {
    lw[i] -= log_total;
    w[i] *= inverse_total;
  }
  weights_changed_ = true;
  negative_detections_ += rasters.size();
  return true;
}

}  // namespace localization
