#include "localization/policies/sample_size.h"

#include <algorithm>
#include <cmath>

#include "localization/policies/kld.h"
#include "localization/policies/resampling.h"

namespace localization {

SampleSize::Draw SampleSize::draw(const ParticleSet& set, const std::vector<double>& w, double offset,
                                  double random_probability, double rounding) const {
  auto random_count = [&](std::size_t n) {
    return std::min(n, static_cast<std::size_t>(std::floor(random_probability * static_cast<double>(n) + rounding)));
  };
  Draw d;
  d.count = kld_.enabled ? min_ : set.size();
  if (!kld_.enabled) {
    d.drawn = low_variance_indices(w, d.count - random_count(d.count), offset);
    return d;
  }
  // Grow the count until it covers the KLD bound of the bins its own draw
  // occupies (uniform samples each count as a new bin). The last draw is
  // the one kept.
  BinCounter bins(kld_.bin_size_xy, kld_.bin_size_theta);
  for (;;) {
    const std::size_t randoms = random_count(d.count);
    bins.clear();
    d.drawn = low_variance_indices(w, d.count - randoms, offset);
    for (std::size_t i : d.drawn) bins.add(set.x[i], set.y[i], set.theta[i]);
    const double bound = kld_sample_bound(bins.count() + randoms, kld_.error, kld_.quantile);
    const std::size_t needed = static_cast<std::size_t>(std::min<double>(
        static_cast<double>(max_), std::max<double>(static_cast<double>(min_), std::ceil(bound))));
    if (needed <= d.count) break;
    d.count = needed;
  }
  return d;
}

}  // namespace localization
