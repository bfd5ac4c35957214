#include "localization/policies/tempering.h"

#include <cmath>
#include <limits>

#include "localization/belief.h"
#include "localization/config.h"
#include "localization/estimate.h"

namespace localization {

Tempering::Tempering(const MclConfig& c)
    : min_ess_fraction_(c.tempering_min_ess_fraction),
      min_spread_(c.tempering_min_spread),
      bin_xy_(c.cluster_bin_size_xy),
      bin_theta_(c.cluster_bin_size_theta) {}

double Tempering::factor(Belief& belief, const std::vector<double>& log_likelihoods, const std::vector<double>& joint,
                         double log_marginal, const std::optional<double>& joint_ess, bool exponent_one) const {
  // Clustering costs more than the size check: only when tempering would act.
  // With the exponent 1 the weights it sizes are `joint`, whose total is
  // log_marginal (the same sums as tempered_effective_sample_size's).
  const double fraction = min_ess_fraction_;
  const ParticleSet& p = belief.particles();
  if (fraction > 0.0 &&
      (exponent_one ? (joint_ess ? *joint_ess : effective_sample_size_of(joint, log_marginal))
                    : tempered_effective_sample_size(p.log_weight, log_likelihoods, 1.0)) < fraction * p.size() &&
      (!tracking_one_hypothesis(belief) || injected_samples_win(joint, belief.injected())))
    return tempering_factor(p.log_weight, log_likelihoods, fraction);
  return 1.0;
}

bool Tempering::injected_samples_win(const std::vector<double>& joint, std::size_t injected) {
  // One scan that hands most of the weight to fresh uniform samples is no
  // proof that the tracked cluster is lost: on the Intel log a scan at
  // 2262.85 s (7 of 60 beams > 0.4 m off the map at the true pose) gave one
  // random pose 7 m away all the weight. Tempered, both keep weight and the
  // next scans decide; after a kidnapping the weight still moves in a few.
  if (injected == 0) return false;
  const std::size_t kept = joint.size() - injected;
  const std::vector<double> tracked(joint.begin(), joint.begin() + static_cast<std::ptrdiff_t>(kept));
  const std::vector<double> uniform(joint.begin() + static_cast<std::ptrdiff_t>(kept), joint.end());
  return log_sum_exp(uniform) > log_sum_exp(tracked);
}

bool Tempering::tracking_one_hypothesis(Belief& belief) const {
  constexpr double kConvergedClusterWeight = 0.9;
  // The uniform samples the last resampling injected are exploration, not
  // hypotheses: counted, they switched tempering on whenever augmented MCL
  // fired, and on the Intel log it fires on ordinary scans (the per-beam
  // likelihood varies from room to room), flattening the weights of a
  // well-tracked cluster for hundreds of scans.
  const ParticleSet& p = belief.particles();
  const std::size_t injected = belief.injected();
  const std::size_t kept = p.size() - injected;
  if (kept == 0) return false;
  // The kept samples' weights normalised among themselves: the values of
  // ParticleSet::normalize and weights() on a copy of them.
  std::vector<double> w(p.log_weight.begin(), p.log_weight.begin() + static_cast<std::ptrdiff_t>(kept));
  const double total = log_sum_exp(w);
  if (!std::isfinite(total)) return false;
  for (double& l : w) l = std::isnan(l) ? -std::numeric_limits<double>::infinity() : l - total;
  world::portable_exp(w.data(), kept, w.data());
  HeaviestCluster c;
  if (injected == 0) {
    // All of the poses, which the estimate after this update groups
    // again: grouped once (the belief's summary).
    c = heaviest_cluster(p, w, belief.summary().members(p, bin_xy_, bin_theta_));
  } else {
    ParticleSet hypotheses;
    hypotheses.x.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(kept));
    hypotheses.y.assign(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(kept));
    hypotheses.theta.assign(p.theta.begin(), p.theta.begin() + static_cast<std::ptrdiff_t>(kept));
    hypotheses.log_weight.assign(kept, 0.0);  // unread: the grouping reads the poses
    c = heaviest_cluster(hypotheses, w, cluster_members(hypotheses, bin_xy_, bin_theta_));
  }
  if (c.weight < kConvergedClusterWeight) return false;
  return std::sqrt(std::max(0.0, c.position_variance)) < min_spread_;
}

}  // namespace localization
