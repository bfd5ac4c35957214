#pragma once
// The particle set as a structure of arrays (x, y, theta, log-weight), so the
// sensor loop reads contiguous doubles. Weights live in log space and are
// normalised with log-sum-exp: the product of hundreds of beam likelihoods
// never underflows.

#include <cstddef>
#include <vector>

#include "world/pose2.h"

namespace localization {

// log(sum(exp(v))) without overflow or underflow; -inf for an empty input or
// when every entry is -inf. NaN entries count as -inf.
double log_sum_exp(const std::vector<double>& values);

// log(exp(a) + exp(b)), exact for -inf operands.
double log_add_exp(double a, double b);

// Effective sample size of the weights exp(log_weights), normalised by
// log_total = log_sum_exp(log_weights) (the caller has it); 0 when it is not finite.
double effective_sample_size_of(const std::vector<double>& log_weights, double log_total);
// Effective sample size of the weights exp(log_weights + factor * log_likelihoods), normalised.
double tempered_effective_sample_size(const std::vector<double>& log_weights, const std::vector<double>& log_likelihoods,
                                      double factor);
// The largest factor in [1e-4, 1] (to 2%) whose tempered effective sample
// size is at least min_ess_fraction * size; 1 when the full likelihood keeps
// it, or when min_ess_fraction <= 0.
double tempering_factor(const std::vector<double>& log_weights, const std::vector<double>& log_likelihoods,
                        double min_ess_fraction);

struct ParticleSet;

// cos and sin of every particle's heading as stored (std::cos, std::sin of
// theta): the sensor kernel, the clusters' means and the compactness check
// all read them for the same poses, once computed.
struct Headings {
  std::vector<double> cos, sin;
};
Headings headings_of(const ParticleSet& set);

struct ParticleSet {
  std::vector<double> x;           // metres, world frame
  std::vector<double> y;           // metres, world frame
  std::vector<double> theta;       // radians, [-pi, pi)
  std::vector<double> log_weight;  // natural log; normalised: log_sum_exp(log_weight) == 0

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  world::Pose2 pose(std::size_t i) const { return {x[i], y[i], theta[i]}; }
  void set_uniform_weights();

  // Subtracts log_sum_exp so the weights sum to one; returns the subtracted
  // value (the log of the total weight before). Returns -inf and leaves the
  // weights untouched when every weight is -inf or NaN (a collapse).
  double normalize();
  // normalize() when the caller has log_sum_exp(log_weight) already (finite):
  // the same bits without a second pass of exp.
  void subtract_log_total(double log_total);

  // Normalised weights (linear), summing to one.
  std::vector<double> weights() const;
  // 1 / sum(w^2) of the normalised weights: between 1 and size().
  double effective_sample_size() const;
};

}  // namespace localization
