// The camera updates of Mcl (issue 13): positive detections, negative
// detections, both weighed at the particles' poses at the capture time.
#include <cmath>
#include <limits>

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
  cos_theta_.resize(particles_.size());
  sin_theta_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    cos_theta_[i] = static_cast<float>(std::cos(particles_.theta[i]));
    sin_theta_[i] = static_cast<float>(std::sin(particles_.theta[i]));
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

bool Mcl::apply_detection(const DetectionModel& model, const DetectionObservation& detection) {
  const DetectionLikelihood likelihood = model(detection);  // validates before anything changes
  if (!initialized_) initialize_global();
  const std::optional<world::Pose2> offset = odometry_from_update_to(detection.stamp);
  if (!offset) return false;
  // Only the position matters (heading uniform): particle ⊕ offset's translation.
  update_heading_cache();
  const double dx = offset->x, dy = offset->y;
  log_likelihoods_.resize(particles_.size());
  for (std::size_t i = 0; i < particles_.size(); ++i)
    log_likelihoods_[i] = likelihood.at(particles_.x[i] + cos_theta_[i] * dx - sin_theta_[i] * dy,
                                        particles_.y[i] + sin_theta_[i] * dx + cos_theta_[i] * dy);
  if (reweigh(log_likelihoods_) != kMinusInf) ++detections_;
  return true;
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
