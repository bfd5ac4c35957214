#pragma once
// The particle set as a structure of arrays (x, y, theta, log-weight), so the
// sensor loop reads contiguous doubles. Weights live in log space and are
// normalised with log-sum-exp: the product of hundreds of beam likelihoods
// never underflows.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "world/portable_math.h"
#include "world/pose2.h"

namespace localization {

// use(i, exp(argument(i))) for i = 0 .. n-1 in order, the exponentials
// taken by chunks with world::portable_exp (vectorised, the same bits on
// every machine). Every per-particle exponential of the filter's weights
// goes through here.
template <class Argument, class Use>
void for_each_exp(std::size_t n, const Argument& argument, const Use& use) {
  constexpr std::size_t kChunk = 256;
  double e[kChunk];
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t m = std::min(kChunk, n - begin);
    for (std::size_t j = 0; j < m; ++j) e[j] = argument(begin + j);
    world::portable_exp(e, m, e);
    for (std::size_t j = 0; j < m; ++j) use(begin + j, e[j]);
  }
}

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

// cos and sin of every particle's heading as stored (world::portable_sincos
// of theta: every per-particle heading's sin and cos in the filter is
// one of these, so cached or not they are the same bits): the sensor kernel, the clusters' means and the compactness check
// all read them for the same poses, once computed.
struct Headings {
  std::vector<double> cos, sin;
};
Headings headings_of(const ParticleSet& set);
// sin and cos of heading i: from `headings` (headings_of the set whose
// headings `theta` are) when given, else computed: the same bits.
inline void heading_sincos(const Headings* headings, const std::vector<double>& theta, std::size_t i, double& sin_theta,
                           double& cos_theta) {
  if (headings) {
    sin_theta = headings->sin[i];
    cos_theta = headings->cos[i];
  } else {
    world::portable_sincos(theta[i], sin_theta, cos_theta);
  }
}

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
