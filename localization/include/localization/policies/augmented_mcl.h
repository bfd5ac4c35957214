#pragma once
// Augmented MCL (Probabilistic Robotics 8.3.5, Table 8.3): slow and fast
// moving averages of the per-beam likelihood; while the fast one is below
// the slow one, the resampling replaces a share of the samples by uniform
// ones (RecoveryParams). Plus a fixed share of random samples, and all of
// them after a collapse.

#include <optional>

#include "localization/config.h"

namespace localization {

class AugmentedMcl {
 public:
  explicit AugmentedMcl(const RecoveryParams& params) : params_(params) {}

  // One update's per-beam log marginal (the geometric mean of the beams'
  // likelihoods, so a scan with fewer valid beams does not look like a
  // kidnapping); nothing happens with alpha_slow or alpha_fast 0.
  void update(double log_per_beam);
  // New particles: the averages start again.
  void restart() { averages_.reset(); }

  // Probability that the next resampling replaces a sample by a uniform one
  // (1 after a collapse).
  double random_sample_probability(bool collapsed) const;

 private:
  RecoveryParams params_;
  struct Averages {
    double log_slow, log_fast;  // logs of the slow and fast averages
  };
  std::optional<Averages> averages_;  // from the first update of the particles on
};

}  // namespace localization
