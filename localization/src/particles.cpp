#include "localization/particles.h"

#include <cmath>
#include <limits>

namespace localization {

namespace {
constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
}

double log_sum_exp(const std::vector<double>& values) {
  double top = kMinusInf;
  for (double v : values)
    if (v > top) top = v;  // NaN compares false: ignored
  if (top == kMinusInf) return kMinusInf;
  if (std::isinf(top)) return top;  // +inf dominates
  double sum = 0.0;  // (adding exp(-inf) = +0 leaves it as it is)
  for_each_exp(
      values.size(), [&](std::size_t i) { return values[i] > kMinusInf ? values[i] - top : kMinusInf; },
      [&](std::size_t, double e) { sum += e; });
  return top + std::log(sum);
}

double log_add_exp(double a, double b) {
  if (a < b) std::swap(a, b);
  if (b == kMinusInf) return a;
  return a + std::log1p(std::exp(b - a));
}

void ParticleSet::resize(std::size_t n) {
  x.resize(n);
  y.resize(n);
  theta.resize(n);
  log_weight.resize(n);
}

void ParticleSet::set_uniform_weights() {
  const double w = size() == 0 ? 0.0 : -std::log(static_cast<double>(size()));
  for (double& l : log_weight) l = w;
}

double ParticleSet::normalize() {
  const double total = log_sum_exp(log_weight);
  if (!std::isfinite(total)) return kMinusInf;
  subtract_log_total(total);
  return total;
}

void ParticleSet::subtract_log_total(double total) {
  for (double& l : log_weight) l = std::isnan(l) ? kMinusInf : l - total;
}

std::vector<double> ParticleSet::weights() const {
  std::vector<double> w(size());
  world::portable_exp(log_weight.data(), size(), w.data());
  return w;
}

Headings headings_of(const ParticleSet& set) {
  Headings h;
  h.cos.resize(set.size());
  h.sin.resize(set.size());
  world::portable_sincos(set.theta.data(), set.size(), h.sin.data(), h.cos.data());
  return h;
}

double ParticleSet::effective_sample_size() const {
  double sum_sq = 0.0;
  for_each_exp(
      size(), [&](std::size_t i) { return 2.0 * log_weight[i]; }, [&](std::size_t, double e) { sum_sq += e; });
  return sum_sq > 0.0 ? 1.0 / sum_sq : 0.0;
}

double effective_sample_size_of(const std::vector<double>& log_weights, double log_total) {
  if (!std::isfinite(log_total)) return 0.0;
  double sum_sq = 0.0;
  for_each_exp(
      log_weights.size(), [&](std::size_t i) { return 2.0 * (log_weights[i] - log_total); },
      [&](std::size_t, double e) { sum_sq += e; });
  return 1.0 / sum_sq;
}

double tempered_effective_sample_size(const std::vector<double>& log_weights, const std::vector<double>& log_likelihoods,
                             double factor) {
  std::vector<double> l(log_weights.size());
  for (std::size_t i = 0; i < l.size(); ++i) l[i] = log_weights[i] + factor * log_likelihoods[i];
  return effective_sample_size_of(l, log_sum_exp(l));
}

double tempering_factor(const std::vector<double>& log_weights, const std::vector<double>& log_likelihoods,
                        double min_ess_fraction) {
  const double target = min_ess_fraction * static_cast<double>(log_weights.size());
  if (min_ess_fraction <= 0.0 || tempered_effective_sample_size(log_weights, log_likelihoods, 1.0) >= target) return 1.0;
  // The size shrinks as the factor grows: bisect in log scale down to 1e-4.
  double lo = 1e-4, hi = 1.0;
  if (tempered_effective_sample_size(log_weights, log_likelihoods, lo) < target) return lo;
  for (int k = 0; k < 30; ++k) {
    const double mid = std::sqrt(lo * hi);
    (tempered_effective_sample_size(log_weights, log_likelihoods, mid) >= target ? lo : hi) = mid;
    if (hi / lo < 1.02) break;
  }
  return lo;
}

}  // namespace localization
