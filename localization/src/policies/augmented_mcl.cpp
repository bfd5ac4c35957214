#include "localization/policies/augmented_mcl.h"

#include <algorithm>
#include <cmath>

#include "localization/particles.h"

namespace localization {

void AugmentedMcl::update(double unoccluded) {
  const RecoveryParams& r = params_;
  if (!(r.alpha_slow > 0.0 && r.alpha_fast > 0.0)) return;
  if (!averages_) {
    averages_ = Averages{unoccluded, unoccluded};
    return;
  }
  Averages& a = *averages_;
  a.log_slow = log_add_exp(std::log1p(-r.alpha_slow) + a.log_slow, std::log(r.alpha_slow) + unoccluded);
  a.log_fast = log_add_exp(std::log1p(-r.alpha_fast) + a.log_fast, std::log(r.alpha_fast) + unoccluded);
}

double AugmentedMcl::random_sample_probability(bool collapsed) const {
  if (collapsed) return 1.0;
  double p = 0.0;
  if (averages_) p = std::max(0.0, 1.0 - std::exp(averages_->log_fast - averages_->log_slow));
  return 1.0 - (1.0 - p) * (1.0 - params_.random_fraction);
}

}  // namespace localization
