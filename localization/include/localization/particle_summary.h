#pragma once
// What a run reads from the particles at every scan (the clustered
// estimate, the paper's error), kept between the scans that leave the
// particles as they were. A filter update comes every few scans (update_min_d,
// update_min_a), and clustering 2000 particles cost more than the rest of a
// scan's bookkeeping (issue 17's profile: 12.7% of an office_tracking run).
//
// The figures are kept with a copy of the set they came from and recomputed
// when the set differs from it bit for bit: no caller has to say when the
// particles changed, and the figures are exactly what a fresh computation
// gives. The comparison reads the four arrays once (a few microseconds at
// 2000 particles).

#include <Eigen/Core>
#include <vector>

#include "localization/estimate.h"
#include "localization/particles.h"
#include "world/pose2.h"

namespace localization {

class ParticleSummary {
 public:
  // estimate_from_particles(particles, bin_xy, bin_theta), the same bits.
  const Estimate& estimate(const ParticleSet& particles, double bin_xy, double bin_theta);
  // cluster_members(particles, bin_xy, bin_theta), kept while the poses stay
  // (a reweighing keeps it): the filter's check of its prior and the
  // estimate of its posterior group the same poses once.
  const ClusterMembers& members(const ParticleSet& particles, double bin_xy, double bin_theta);
  // particles.weights(), kept while the weights stay: the estimate, the
  // paper's error and the next resampling read the same ones.
  const std::vector<double>& weights(const ParticleSet& particles);
  // headings_of(particles), kept while the poses stay.
  const Headings& headings(const ParticleSet& particles);
  // Sum of w_i * |p_i (+) motion - reference| (metres): each particle moved
  // by `motion` (robot frame), as particles.pose(i).transform_point(motion's
  // translation) gives it, the same bits.
  double mean_sample_distance(const ParticleSet& particles, const world::Pose2& motion, const Eigen::Vector2d& reference);
  // particles.effective_sample_size(), the same bits: a run asks at every
  // scan and the resampling once more, for weights that change once per update.
  double effective_sample_size(const ParticleSet& particles);

 private:
  // Compares `particles` with the copy; on a difference copies them and
  // drops every figure (all but the members when only the weights differ).
  void follow(const ParticleSet& particles);
  // weights() and headings() of of_, for callers that have just followed.
  const std::vector<double>& kept_weights();
  const Headings& kept_headings();

  ParticleSet of_;  // the set the figures below came from
  bool have_estimate_ = false;
  double bin_xy_ = 0.0, bin_theta_ = 0.0;
  Estimate estimate_;
  bool have_members_ = false;  // of of_'s poses, with members_bin_xy_, members_bin_theta_
  double members_bin_xy_ = 0.0, members_bin_theta_ = 0.0;
  ClusterMembers members_;
  bool have_headings_ = false;  // of of_'s poses
  Headings headings_;
  bool have_ess_ = false;
  double ess_ = 0.0;
  // Per particle: linear weight (while the weights stay), cos and sin of
  // the heading as Pose2 normalises it (while the poses stay).
  bool have_weights_ = false, have_pose_trig_ = false;
  std::vector<double> weight_, cos_, sin_;
};

}  // namespace localization
