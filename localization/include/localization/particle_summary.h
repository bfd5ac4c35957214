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
#include <optional>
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
  // Each figure of of_ once computed (with the bins it was computed for);
  // dropped when of_ changes (the pose figures only when the poses do).
  struct Binned {
    double bin_xy = 0.0, bin_theta = 0.0;
  };
  struct EstimateOf : Binned {
    Estimate estimate;
  };
  struct MembersOf : Binned {
    ClusterMembers members;
  };
  std::optional<EstimateOf> estimate_;
  std::optional<MembersOf> members_;    // of the poses
  std::optional<Headings> headings_;    // of the poses
  std::optional<double> ess_;
  std::optional<std::vector<double>> weight_;  // linear, per particle
  // cos and sin of each heading as Pose2 normalises it (of the poses).
  struct PoseTrig {
    std::vector<double> cos, sin;
  };
  std::optional<PoseTrig> pose_trig_;
};

}  // namespace localization
