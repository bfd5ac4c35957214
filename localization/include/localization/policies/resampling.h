#pragma once
// Low-variance (systematic) resampling, Probabilistic Robotics 4.3, Table
// 4.4: one random offset, then `count` evenly spaced pointers through the
// cumulative weights. O(N + count); a particle of weight w is drawn
// floor(w * count) or ceil(w * count) times.

#include <cstddef>
#include <random>
#include <vector>

namespace localization {

// Indices of the drawn particles, ascending. `weights` are linear, need not
// sum to one, and must have a positive sum; offset in [0, 1) is the random
// start as a fraction of one pointer spacing.
std::vector<std::size_t> low_variance_indices(const std::vector<double>& weights, std::size_t count, double offset);

// Selective resampling (Doucet; Grisetti et al. 2007): resample only when
// the effective sample size is below fraction * size.
inline bool needs_resampling(double effective_sample_size, std::size_t size, double fraction) {
  return effective_sample_size < fraction * static_cast<double>(size);
}

}  // namespace localization
