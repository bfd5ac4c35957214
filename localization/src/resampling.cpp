#include "localization/resampling.h"

#include <cassert>

namespace localization {

std::vector<std::size_t> low_variance_indices(const std::vector<double>& weights, std::size_t count, double offset) {
  assert(offset >= 0.0 && offset < 1.0);
  std::vector<std::size_t> drawn;
  drawn.reserve(count);
  assert(!weights.empty());
  // The cumulative weights, summed in order; the last is the total.
  std::vector<double> cumulative(weights.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) cumulative[i] = sum += weights[i];
  const double total = cumulative.back();
  assert(total > 0.0);
  const double step = total / static_cast<double>(count);
  // A merge of the pointers (offset, offset + step, ...) into the cumulative
  // weights without a branch on either (a pointer's particle is as
  // unpredictable as the weights; the branches were 15 ns a particle): each
  // step either moves to the next particle or draws this one and moves the
  // pointer. ">=": a zero weight is never drawn, even by a pointer at 0.
  // Rounding can leave the last pointers a hair past the total: clamp to
  // the last particle. Adding 0.0 to the (non-negative) pointer keeps its bits.
  drawn.resize(count);
  double pointer = offset * step;
  const std::size_t last = weights.size() - 1;
  std::size_t i = 0;
  for (std::size_t m = 0; m < count;) {
    const bool next = pointer >= cumulative[i] && i < last;
    drawn[m] = i;
    i += next;
    m += !next;
    pointer += next ? 0.0 : step;
  }
  return drawn;
}

}  // namespace localization
