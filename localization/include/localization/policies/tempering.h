#pragma once
// Likelihood tempering (MclConfig::tempering_min_ess_fraction): when a
// scan's full likelihood would leave too few samples effective, its
// log-likelihoods are scaled by the largest factor in (0, 1] that keeps
// enough, unless the filter is tracking one hypothesis (and the uniform
// samples just injected would not take most of the weight).

#include <cstddef>
#include <optional>
#include <vector>

namespace localization {

class Belief;
struct MclConfig;

class Tempering {
 public:
  explicit Tempering(const MclConfig& config);

  // The factor for this scan's log-likelihoods (already scaled by
  // MclConfig::laser_likelihood_exponent; `exponent_one`: that is 1); joint:
  // the belief's log-weights plus the unscaled log-likelihoods, log_marginal
  // its log_sum_exp, joint_ess its effective sample size when at hand.
  double factor(Belief& belief, const std::vector<double>& log_likelihoods, const std::vector<double>& joint,
                double log_marginal, const std::optional<double>& joint_ess, bool exponent_one) const;

  // The heaviest cluster of the tracked samples (not the injected uniform
  // ones) holds >= 90% of their weight and is compact (tempering_min_spread).
  bool tracking_one_hypothesis(Belief& belief) const;
  // The injected uniform samples would take most of the weight (joint: old
  // log-weights plus this scan's log-likelihoods).
  static bool injected_samples_win(const std::vector<double>& joint, std::size_t injected);

 private:
  double min_ess_fraction_, min_spread_, bin_xy_, bin_theta_;
};

}  // namespace localization
