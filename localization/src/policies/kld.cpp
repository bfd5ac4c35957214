#include "localization/policies/kld.h"

#include <algorithm>
#include <cmath>

#include "../floor_to_long.h"

namespace localization {

double kld_sample_bound(std::size_t k, double epsilon, double z) {
  if (k <= 1) return 1.0;
  const double km1 = static_cast<double>(k - 1);
  const double a = 2.0 / (9.0 * km1);
  const double b = 1.0 - a + std::sqrt(a) * z;
  return km1 / (2.0 * epsilon) * b * b * b;
}

BinCounter::BinCounter(double bin_size_xy, double bin_size_theta)
    : inverse_xy_(1.0 / bin_size_xy), inverse_theta_(1.0 / bin_size_theta) {}

void BinCounter::add(double x, double y, double theta) {
  // 24 bits per axis: bins of 0.5 m cover +-4000 km, plenty for any map.
  auto bits = [](double v) { return static_cast<std::uint64_t>(floor_to_long(v) & 0xFFFFFF); };
  keys_.push_back(bits(x * inverse_xy_) << 40 | bits(y * inverse_xy_) << 16 | (bits(theta * inverse_theta_) & 0xFFFF));
}

std::size_t BinCounter::count() {
  // Sorting beats hashing for the few thousand keys of one resampling.
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  return keys_.size();
}

}  // namespace localization
