#pragma once
// KLD-sampling (Fox 2003; Probabilistic Robotics 8.3.7, Table 8.4): the number
// of samples needed so that, with probability 1 - delta, the KL divergence
// between the sample-based and the true posterior stays below epsilon, given
// the number k of histogram bins the samples occupy.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace localization {

// (k - 1) / (2 epsilon) * (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) z)^3, the
// Wilson-Hilferty approximation of the chi-square quantile; 1 for k <= 1.
double kld_sample_bound(std::size_t occupied_bins, double epsilon, double quantile);

// Counts the distinct (x, y, theta) bins of a set of poses.
class BinCounter {
 public:
  BinCounter(double bin_size_xy, double bin_size_theta);
  void clear() { keys_.clear(); }
  void add(double x, double y, double theta);
  // Distinct bins added since clear().
  std::size_t count();

 private:
  double inverse_xy_, inverse_theta_;
  std::vector<std::uint64_t> keys_;
};

}  // namespace localization
