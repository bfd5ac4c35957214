#include "experiments/statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace experiments {
namespace {

constexpr double kZ975 = 1.959963984540054;  // the standard normal's 0.975 quantile

// Continued fraction of the incomplete beta function, modified Lentz
// (Numerical Recipes 3rd ed., 6.4, betacf).
double beta_continued_fraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < 1e-15) break;
  }
  return h;
}

// I_x(a, b), the regularized incomplete beta function.
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

// P(T <= t) for Student's t with df degrees of freedom.
double t_cdf(double t, double df) {
  const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));
  return t >= 0 ? 1.0 - tail : tail;
}

}  // namespace

double t_quantile(double p, double df) {
  assert(df >= 1.0 && p > 0.0 && p < 1.0);
  if (p < 0.5) return -t_quantile(1.0 - p, df);
  // t_cdf is increasing; for p <= 1 - 1e-12 and df >= 1 the quantile is below 1e12.
  double lo = 0.0, hi = 1.0;
  while (t_cdf(hi, df) < p && hi < 1e12) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Estimate mean_t_interval(const std::vector<double>& values, double floor) {
  Estimate e;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++e.n;
  if (e.n == 0) {
    e.mean = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  e.mean = sum / static_cast<double>(e.n);
  if (e.n < 2) return e;
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - e.mean) * (v - e.mean);
  const double n = static_cast<double>(e.n);
  const double half = t_quantile(0.975, n - 1.0) * std::sqrt(ss / (n - 1.0)) / std::sqrt(n);
  e.low = std::max(e.mean - half, floor);
  e.high = e.mean + half;
  return e;
}

Share wilson_interval(std::size_t k, std::size_t n) {
  assert(k <= n);
  Share s{k, n, std::numeric_limits<double>::quiet_NaN(), 0.0, 1.0};
  if (n == 0) return s;
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = kZ975 * kZ975;
  const double centre = (p + z2 / (2.0 * nn)) / (1.0 + z2 / nn);
  const double half = kZ975 / (1.0 + z2 / nn) * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn));
  s.share = p;
  s.low = std::max(0.0, centre - half);
  s.high = std::min(1.0, centre + half);
  return s;
}

}  // namespace experiments
