#include "localization/policies/resampling.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace localization {
namespace {

// The pointers' merge into the cumulative weights, one step at a time,
// without a branch on either: each step either moves to the next particle or
// draws this one and moves the pointer. ">=": a zero weight is never drawn,
// even by a pointer at 0. Rounding can leave the last pointers a hair past
// the total: clamp to the last particle. Adding 0.0 to the (non-negative)
// pointer keeps its bits. Each step waits for the last one's load (10
// cycles), so this serves only weights the search below cannot take.
void merge_pointers(const std::vector<double>& cumulative, std::size_t count, double step, double offset,
                    std::size_t* drawn) {
  double pointer = offset * step;
  const std::size_t last = cumulative.size() - 1;
  std::size_t i = 0;
  for (std::size_t m = 0; m < count;) {
    const bool next = pointer >= cumulative[i] && i < last;
    drawn[m] = i;
    i += next;
    m += !next;
    pointer += next ? 0.0 : step;
  }
}

}  // namespace

std::vector<std::size_t> low_variance_indices(const std::vector<double>& weights, std::size_t count, double offset) {
  assert(offset >= 0.0 && offset < 1.0);
  assert(!weights.empty());
  std::vector<std::size_t> drawn(count);
  if (count == 0) return drawn;
  // The cumulative weights, summed in order; the last is the total.
  std::vector<double> cumulative(weights.size());
  double sum = 0.0;
  bool ordered = true;  // every weight >= 0 (NaN is not): the sums never decrease
  for (std::size_t i = 0; i < weights.size(); ++i) {
    ordered = ordered && weights[i] >= 0.0;
    cumulative[i] = sum += weights[i];
  }
  const double total = cumulative.back();
  assert(total > 0.0);
  const double step = total / static_cast<double>(count);
  if (!ordered || !std::isfinite(total) || !(step > 0.0)) {
    merge_pointers(cumulative, count, step, offset, drawn.data());
    return drawn;
  }
  // The merge's answer without its chain of dependent steps. Its pointers
  // are p_0 = offset * step, p_m = p_{m-1} + step (one add per draw), and
  // pointer m draws the first particle whose cumulative weight exceeds p_m
  // (or the last one). With both sequences non-decreasing, that particle is
  // #{i < last : c_i <= m}, where c_i = #{m : p_m < cumulative[i]}, the
  // pointers particle i's sum lies above. Each c_i is found on its own
  // (guessed from the spacing, then stepped to the exact bound), so the
  // particles do not wait for each other.
  std::vector<double> pointer(count);
  pointer[0] = offset * step;
  for (std::size_t m = 1; m < count; ++m) pointer[m] = pointer[m - 1] + step;
  const std::size_t last = weights.size() - 1;
  std::vector<std::size_t> starts(count + 1, 0);  // starts[c]: particles i < last with c_i == c
  const double inverse_step = 1.0 / step;
  for (std::size_t i = 0; i < last; ++i) {
    const double c = cumulative[i];
    const double guess = std::floor((c - pointer[0]) * inverse_step) + 1.0;
    std::size_t k = guess <= 0.0 ? 0 : guess >= static_cast<double>(count) ? count : static_cast<std::size_t>(guess);
    while (k > 0 && pointer[k - 1] >= c) --k;
    while (k < count && pointer[k] < c) ++k;
    ++starts[k];
  }
  std::size_t particle = 0;
  for (std::size_t m = 0; m < count; ++m) drawn[m] = particle += starts[m];
  return drawn;
}

}  // namespace localization
