#pragma once
// The occlusion rule (RecoveryParams::occlusion_margin): while one compact
// hypothesis is tracked, the beams that end well short of the map's range at
// its mean (a crowd, furniture the map lacks) are left out of what augmented
// MCL averages, so that occlusion alone does not read as a kidnapping
// (localization/README.md "A crowd is not a kidnapping"). With the
// likelihood field only.

#include <memory>
#include <optional>
#include <vector>

#include "localization/sensor/laser_model.h"
#include "localization/sensor/likelihood_field.h"
#include "localization/sensor/occluded_beams.h"
#include "world/measurements.h"
#include "world/ray_cast.h"

namespace localization {

class OcclusionRule {
 public:
  // `params`: the likelihood field's (beams and range as it selects them);
  // `margin`: metres (> 0).
  OcclusionRule(const world::OccupancyGrid& map, const LikelihoodFieldParams& params, double margin);

  // The per-beam log marginal of `set` (joint: its log-weights plus this
  // scan's log-likelihoods by `field`, log_marginal its log_sum_exp) over
  // the beams that are not short at `tracked`; over all `beams` when there
  // is no tracked mean, log_marginal is not finite, no beam or every beam
  // is short, or the rest explains nothing. Keeps the short beams
  // (last_short_count, last_classes) for the odometry check.
  double log_per_beam(LaserModel& laser, Field field, const world::LaserScan& scan, const ParticleSet& set,
                      ParticleSummary* summary, const std::vector<double>& joint, double log_marginal,
                      std::size_t beams, const std::optional<world::Pose2>& tracked);
  // The beams the last log_per_beam left out (0: none), and their classes then.
  std::size_t last_short_count() const { return last_short_; }
  const std::vector<ClassifiedBeam>& last_classes() const { return classes_; }

  // The scan's beams classified at `robot` (classify_beams with the map's clearance).
  std::vector<ClassifiedBeam> classify(const world::LaserScan& scan, const world::Pose2& robot) const;
  // log_sum_exp of `joint` less each pose's log-likelihood of `occluded`'s
  // beams (a copy of the scan with only those, keep_only) by `field`: the
  // marginal of the other beams under the same weights.
  static double unoccluded_log_marginal(LaserModel& laser, Field field, const world::LaserScan& occluded,
                                        const ParticleSet& set, ParticleSummary* summary,
                                        const std::vector<double>& joint);

 private:
  LikelihoodFieldParams params_;
  double margin_;
  std::unique_ptr<world::RayCaster> caster_;  // the map and its clearance
  std::size_t last_short_ = 0;
  std::vector<ClassifiedBeam> classes_;
};

}  // namespace localization
