#include "localization/resampling.h"

#include <cassert>

namespace localization {

std::vector<std::size_t> low_variance_indices(const std::vector<double>& weights, std::size_t count, double offset) {
  assert(offset >= 0.0 && offset < 1.0);
  std::vector<std::size_t> drawn;
  drawn.reserve(count);
  double total = 0.0;
  for (double w : weights) total += w;
  assert(total > 0.0 && !weights.empty());
  const double step = total / static_cast<double>(count);
  double pointer = offset * step;
  double cumulative = weights[0];
  std::size_t i = 0;
  for (std::size_t m = 0; m < count; ++m) {
    // ">=": a zero weight is never drawn, even by a pointer at 0. Rounding
    // can leave the last pointers a hair past the total: clamp to the last particle.
    while (pointer >= cumulative && i + 1 < weights.size()) cumulative += weights[++i];
    drawn.push_back(i);
    pointer += step;
  }
  return drawn;
}

}  // namespace localization
