#pragma once
// The belief: the particle set, what is derived from it (computed when first
// asked after a change, forgotten by the change) and what the last
// weighings and resampling left pending. Every change of the particles goes
// through one of the methods below, so no caller has to say what it
// invalidated.

#include <cstddef>
#include <optional>
#include <vector>

#include "localization/particle_summary.h"
#include "localization/particles.h"

namespace localization {

class Belief {
 public:
  const ParticleSet& particles() const { return particles_; }
  std::size_t size() const { return particles_.size(); }
  // The last resampling's uniform samples, at the end of the arrays:
  // exploration, not hypotheses (0 until a resampling injects some).
  std::size_t injected() const { return injected_; }
  // The samples before them: the hypotheses the filter tracks.
  std::size_t tracked() const { return size() - std::min(injected_, size()); }
  // Evidence came since the last resampling (a weighing, a collapse, a
  // resetting): the next update resamples first.
  bool weighed_since_resampling() const { return weighed_; }
  // The last weighing explained nothing: the next resampling draws uniform samples only.
  bool collapsed() const { return collapsed_; }
  std::size_t collapse_count() const { return collapses_; }

  // The estimate, the paper's error, the weights and headings of the set
  // as it is (ParticleSummary: recomputed when the set differs).
  ParticleSummary& summary() const { return summary_; }
  // The headings' cos and sin as floats, for the camera updates: a sincos
  // per particle costs more than the whole negative update (see
  // localization_bench); floats halve the memory traffic, and 6e-8 relative
  // error on a few centimetres of offset is nothing.
  struct FloatHeadings {
    std::vector<float> cos, sin;
  };
  const FloatHeadings& float_headings();

  // Drawn anew (initialization): uniform weights, nothing pending.
  void start(ParticleSet poses);
  // The resampling's outcome: `next` (uniform weights, its last `injected`
  // samples uniform ones), or nothing when it kept the set (selective
  // resampling). Either way no evidence is pending and nothing collapsed.
  void resampled(std::optional<ParticleSet> next, std::size_t injected);
  // The set to move in place (the motion update) or to replace (the
  // odometry check's motion): forgets everything derived from it.
  ParticleSet& move();
  // Poses and weights to change in place as evidence (sensor resetting):
  // forgets what was derived; evidence pending, no collapse.
  ParticleSet& redistribute();

  // Adds per-particle log-likelihoods; returns the log of the average
  // likelihood (the marginal), or -inf on a collapse: no particle explains
  // the measurement, the weights stay and the next resampling starts over
  // from uniform samples.
  double reweigh(const std::vector<double>& log_likelihoods);
  // Makes `updated` (swapped out) the log-weights, normalised by its
  // log_sum_exp `log_total` (finite): reweigh's last step, for a caller that has the sums.
  void take_log_weights(std::vector<double>& updated, double log_total);
  // The log-weights and their exponentials, for an update that changes both
  // in step (the negative detection normalises without an exp per
  // particle: 36 ns per particle through reweigh at 2000, 3 with this).
  // Their exponentials are the ones kept since the last other change of the
  // weights (computed when there are none); evidence pending.
  struct WeightsInStep {
    double* log_weight;
    double* weight;
  };
  WeightsInStep weights_in_step();

 private:
  // Forgets the figures kept beside the summary.
  void forget_derived();

  ParticleSet particles_;
  std::size_t injected_ = 0;
  bool weighed_ = false;
  bool collapsed_ = false;
  std::size_t collapses_ = 0;
  mutable ParticleSummary summary_;
  std::optional<FloatHeadings> float_headings_;
  // exp(log_weight) as the negative update keeps them in step.
  std::optional<std::vector<double>> linear_weights_;
};

}  // namespace localization
