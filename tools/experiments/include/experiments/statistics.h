#pragma once
// The confidence intervals of the sweep tables and figures. All closed-form
// and deterministic (no resampling, so no seed): Student's t for means,
// Wilson's score interval for shares.

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace experiments {

// The p-quantile of Student's t distribution with `df` degrees of freedom
// (df >= 1, 0 < p < 1): the inverse of its CDF, through the regularized
// incomplete beta function (Numerical Recipes 3rd ed., 6.4 and 6.14.9),
// solved by bisection to 1e-12. t_quantile(0.975, 9) = 2.2622.
double t_quantile(double p, double df);

// A mean with its two-sided 95% interval.
struct Estimate {
  std::size_t n = 0;
  double mean = 0.0;
  std::optional<double> low, high;  // none when n < 2
};

// Mean and t interval mean +- t(0.975, n-1) s / sqrt(n) of the finite
// values (NaN and infinities left out). n = 0: mean NaN. For a quantity
// that cannot go below `floor` (a time, an error: 0) the interval is cut
// there, as the figure's band is: skewed samples (most seeds at 0 s, one
// late) otherwise give a low end below 0.
Estimate mean_t_interval(const std::vector<double>& values,
                         double floor = -std::numeric_limits<double>::infinity());

// A share k/n with Wilson's 95% score interval (Wilson 1927; Agresti & Coull
// 1998): unlike the normal approximation it stays inside [0, 1] and does not
// collapse to a point when k = 0 or k = n, as with 10 converged seeds of 10.
struct Share {
  std::size_t k = 0, n = 0;
  double share = 0.0;  // NaN when n = 0
  double low = 0.0, high = 0.0;
};
Share wilson_interval(std::size_t k, std::size_t n);

}  // namespace experiments
