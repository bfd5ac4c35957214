#include "localization/policies/occlusion.h"

#include <cmath>

#include "localization/particles.h"
#include "localization/sensor/laser_beams.h"
#include "world/distance_field.h"

namespace localization {

OcclusionRule::OcclusionRule(const world::OccupancyGrid& map, const LikelihoodFieldParams& params, double margin)
    : params_(params), margin_(margin) {
  // Far enough that a cast jumps through open space (cast_ray skips the
  // clearance less 1.5 cells); the jumps never change its answer.
  constexpr double kClearanceCap = 5.0;
  const world::DistanceField clearance(map, kClearanceCap);
  caster_ = std::make_unique<world::RayCaster>(map, &clearance);  // holds its own copy
}

std::vector<ClassifiedBeam> OcclusionRule::classify(const world::LaserScan& scan, const world::Pose2& robot) const {
  return classify_beams(*caster_, scan, robot, params_.max_beams, effective_max_range(scan, params_.max_range), margin_);
}

double OcclusionRule::log_per_beam(LaserModel& laser, Field field, const world::LaserScan& scan, const ParticleSet& set,
                                   ParticleSummary* summary, const std::vector<double>& joint, double log_marginal,
                                   std::size_t beams, const std::optional<world::Pose2>& tracked) {
  last_short_ = 0;
  const double all = log_marginal / static_cast<double>(beams);
  if (!std::isfinite(log_marginal) || !tracked) return all;
  const std::vector<ClassifiedBeam> classes = classify(scan, *tracked);
  const std::size_t n_short = count_fit(classes, BeamFit::kShort);
  // All short is no pose's evidence either way (a wall of people, a wrong
  // pose facing a wall): the whole scan counts.
  if (n_short == 0 || n_short >= beams) return all;
  classes_ = classes;
  last_short_ = n_short;
  const double log_rest =
      unoccluded_log_marginal(laser, field, keep_only(scan, classes, BeamFit::kShort), set, summary, joint);
  if (!std::isfinite(log_rest)) {
    last_short_ = 0;
    return all;
  }
  return log_rest / static_cast<double>(beams - n_short);
}

double OcclusionRule::unoccluded_log_marginal(LaserModel& laser, Field field, const world::LaserScan& occluded,
                                              const ParticleSet& set, ParticleSummary* summary,
                                              const std::vector<double>& joint) {
  std::vector<double> short_part;
  laser.log_likelihoods(laser.read(occluded), field, set, short_part, summary);
  std::vector<double> rest(joint.size());
  for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = joint[i] - short_part[i];
  return log_sum_exp(rest);
}

}  // namespace localization
