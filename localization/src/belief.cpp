#include "localization/belief.h"

#include <cmath>
#include <limits>

namespace localization {

const Belief::FloatHeadings& Belief::float_headings() {
  if (!float_headings_) {
    // The laser update's headings of these poses when it has them (summary_).
    const Headings& h = summary_.headings(particles_);
    FloatHeadings f;
    f.cos.resize(particles_.size());
    f.sin.resize(particles_.size());
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      f.cos[i] = static_cast<float>(h.cos[i]);
      f.sin[i] = static_cast<float>(h.sin[i]);
    }
    float_headings_ = std::move(f);
  }
  return *float_headings_;
}

void Belief::forget_derived() {
  float_headings_.reset();
  linear_weights_.reset();
}

void Belief::start(ParticleSet poses) {
  particles_ = std::move(poses);
  particles_.set_uniform_weights();
  injected_ = 0;
  weighed_ = collapsed_ = false;
  forget_derived();
}

void Belief::resampled(std::optional<ParticleSet> next, std::size_t injected) {
  weighed_ = collapsed_ = false;
  injected_ = injected;
  if (next) particles_ = std::move(*next);
  forget_derived();
}

ParticleSet& Belief::move() {
  forget_derived();
  return particles_;
}

ParticleSet& Belief::redistribute() {
  forget_derived();
  weighed_ = true;
  collapsed_ = false;
  return particles_;
}

double Belief::reweigh(const std::vector<double>& log_likelihoods) {
  // The marginal sum_i w_i L_i: log_sum_exp of the new log-weights (the old
  // ones are normalised).
  const std::vector<double>& lw = particles_.log_weight;
  std::vector<double> updated(lw.size());
  for (std::size_t i = 0; i < lw.size(); ++i) updated[i] = lw[i] + log_likelihoods[i];
  const double log_marginal = log_sum_exp(updated);
  if (!std::isfinite(log_marginal)) {
    ++collapses_;
    collapsed_ = true;
    weighed_ = true;
    return -std::numeric_limits<double>::infinity();
  }
  take_log_weights(updated, log_marginal);
  return log_marginal;
}

void Belief::take_log_weights(std::vector<double>& updated, double log_total) {
  particles_.log_weight.swap(updated);
  particles_.subtract_log_total(log_total);  // normalize() without summing again
  weighed_ = true;
  linear_weights_.reset();
}

Belief::WeightsInStep Belief::weights_in_step() {
  if (!linear_weights_) linear_weights_ = particles_.weights();
  weighed_ = true;
  return {particles_.log_weight.data(), linear_weights_->data()};
}

}  // namespace localization
