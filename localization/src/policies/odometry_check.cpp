#include "localization/policies/odometry_check.h"

#include <algorithm>
#include <cmath>

#include "localization/estimate.h"
#include "localization/motion/odometry_model.h"
#include "localization/policies/occlusion.h"
#include "localization/sensor/occluded_beams.h"
#include "world/random.h"

namespace localization {

namespace {
// The recent per-beam log marginal's moving average, rate per update.
constexpr double kRecentRate = 0.1;
}  // namespace

OdometryCheck::OdometryCheck(const OdometryCheckParams& params, const OdometryMotionParams& motion, double max_spread,
                             std::uint64_t seed)
    : params_(params), motion_(motion), max_spread_(max_spread), rng_(world::splitmix64(seed ^ 0x6F646F6D65747279ULL)) {}  // "odometry" in ASCII: the check's own engine

void OdometryCheck::record(double log_per_beam) {
  recent_ = recent_ ? *recent_ + kRecentRate * (log_per_beam - *recent_) : log_per_beam;
}

std::optional<OdometryCheck::Replacement> OdometryCheck::check(LaserModel& laser, const LaserReading& reading, Field field,
                                                               const world::LaserScan& scan, bool reversed,
                                                               const ParticleSet& moved, std::size_t injected,
                                                               const std::vector<double>& joint, double log_marginal,
                                                               double path_xy, double path_theta,
                                                               const OcclusionRule* occlusion) {
  const std::size_t beams = reading.beams;
  const OdometryCheckParams& p = params_;
  const double n_beams = static_cast<double>(beams);
  // A scan that the moved particles explain much worse than the recent ones
  // starts a check (a collapse, -inf, does too), and so does odometry that
  // went back on itself: in a corridor a wrong motion along it costs the
  // scan little.
  if (!recent_) return std::nullopt;
  const double recent = *recent_;
  if (!reversed && log_marginal / n_beams >= recent - p.trigger_drop) return std::nullopt;
  // The estimate before the motion, from the tracked samples (not the
  // uniform ones the last resampling injected): one compact hypothesis, or
  // no check (there is no "previous estimate" to search around).
  const std::size_t kept = before_motion_.size() - std::min(injected, before_motion_.size());
  if (kept == 0) return std::nullopt;
  const std::optional<world::Pose2> compact = compact_mean(before_motion_, kept, max_spread_);
  if (!compact) return std::nullopt;
  ++checks_;
  const world::Pose2 previous = *compact;
  const world::Pose2 best =
      match_scan(laser, reading, field, previous, path_xy + p.margin_xy, std::min(M_PI, path_theta + p.margin_theta));
  const world::Pose2 matched = previous.between(best);
  // The two motions are compared on equal terms: every sample moved by the
  // matched motion with the motion model's noise for it, as the odometry's
  // motion was (a sharper set would win every comparison by being sharp).
  auto marginal_of = [&](const ParticleSet& set, std::vector<double>& likelihoods, std::vector<double>& set_joint) {
    laser.log_likelihoods(reading, field, set, likelihoods);
    set_joint.resize(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) set_joint[i] = set.log_weight[i] + likelihoods[i];
    return log_sum_exp(set_joint);
  };
  ParticleSet hypothesis = before_motion_;
  const OdometryMotion motion = OdometryMotionModel(motion_)(OdometryMotionModel::decompose(previous, best));
  motion.sample(hypothesis.x.data(), hypothesis.y.data(), hypothesis.theta.data(), hypothesis.size(), rng_);
  std::vector<double> likelihoods, hypothesis_joint;
  const double hypothesis_marginal = marginal_of(hypothesis, likelihoods, hypothesis_joint);
  // Taken when it explains the scan as the recent scans were explained (a
  // kidnapping leaves nothing near the old estimate that does) and beats
  // the odometry by the prior odds of a fault.
  const bool explains = hypothesis_marginal / n_beams >= recent - p.accept_drop;
  // Beats it by the prior odds of a fault, and by at least the drop that
  // started the check per beam: a total over 512 correlated beams (the UoB
  // bag) overstates the evidence, and there a crowd made matches 5 cm off
  // win by 9-19 nats, 0.03-0.05 nats per beam (80.7% within 10 cm against 81.9%).
  // Both without the beams that are short at the odometry's pose and at
  // the match alike: people in front of the laser are in front of it
  // from either pose. In a crowd they made a match a little off, fitting
  // people to the map, win (UoB bag, localization/README.md "A crowd is
  // not a kidnapping"); a beam short only at the odometry's pose is
  // evidence of its error and counts.
  double odometry_rest = log_marginal, hypothesis_rest = hypothesis_marginal;
  std::size_t rest_beams = beams;
  if (occlusion && occlusion->last_short_count() > 0) {
    std::vector<ClassifiedBeam> both = occlusion->last_classes();
    const std::vector<ClassifiedBeam> at_match = occlusion->classify(scan, best);
    for (std::size_t k = 0; k < both.size() && k < at_match.size(); ++k)
      if (at_match[k].fit != BeamFit::kShort) both[k].fit = BeamFit::kAsMapped;
    const std::size_t n_both = count_fit(both, BeamFit::kShort);
    if (n_both > 0 && n_both < beams) {
      const world::LaserScan occluded = keep_only(scan, both, BeamFit::kShort);
      odometry_rest = OcclusionRule::unoccluded_log_marginal(laser, field, occluded, moved, nullptr, joint);
      hypothesis_rest =
          OcclusionRule::unoccluded_log_marginal(laser, field, occluded, hypothesis, nullptr, hypothesis_joint);
      rest_beams = beams - n_both;
    }
  }
  const bool better = !std::isfinite(log_marginal) ||
                      (hypothesis_rest - odometry_rest >= p.min_log_ratio &&
                       (hypothesis_rest - odometry_rest) / static_cast<double>(rest_beams) >= p.trigger_drop);
  if (!explains || !better) return std::nullopt;
  // Taken, the samples are drawn around the match with half the search's
  // coarse step (what the match is sure of), not with the motion model's
  // noise for a motion the odometry did not measure (on the Intel log's 2 m
  // between scans 0.6 m and 0.6 rad: in a corridor the scan then settled on
  // a heading 14 degrees off).
  for (std::size_t i = 0; i < hypothesis.size(); ++i) {
    const world::Pose2 there = before_motion_.pose(i).compose(matched);
    hypothesis.x[i] = there.x + 0.5 * kMatchStepXy * world::standard_normal(rng_);
    hypothesis.y[i] = there.y + 0.5 * kMatchStepXy * world::standard_normal(rng_);
    hypothesis.theta[i] = world::normalize_angle(there.theta + 0.5 * kMatchStepTheta * world::standard_normal(rng_));
  }
  Replacement r;
  r.log_marginal = marginal_of(hypothesis, r.log_likelihoods, r.joint);
  r.particles = std::move(hypothesis);
  ++rejections_;
  return r;
}

world::Pose2 OdometryCheck::match_scan(LaserModel& laser, const LaserReading& reading, Field field,
                                       const world::Pose2& centre, double radius_xy, double radius_theta) {
  // Coarse steps of 0.1 m and 0.05 rad (the likelihood field's 0.15 m
  // sigma, and 25 cm at 5 m range), then two refinements by 4 around the best.
  double step_xy = kMatchStepXy, step_theta = kMatchStepTheta;
  // A differential drive moves along its heading: the chord of a motion
  // points (forwards or backwards) within the headings it passed, so within
  // radius_theta of the start heading. Sideways motions are not searched
  // (Intel log at 2262.85 s, fault free: a scan with 7 of 60 beams far off
  // the map fitted best 1.4 m sideways, turned 0.47 rad, after 1 m ahead).
  const double cos_c = std::cos(centre.theta), sin_c = std::sin(centre.theta);
  auto drivable = [&](double x, double y) {
    const double dx = x - centre.x, dy = y - centre.y;
    const double ahead = cos_c * dx + sin_c * dy, left = -sin_c * dx + cos_c * dy;
    if (ahead * ahead + left * left < kMatchStepXy * kMatchStepXy) return true;
    const double bearing = std::abs(std::atan2(left, ahead));
    return std::min(bearing, M_PI - bearing) <= radius_theta;
  };
  world::Pose2 best = centre;
  double reach_xy = radius_xy, reach_theta = radius_theta;
  ParticleSet candidates;
  std::vector<double> scores;
  for (int level = 0; level < 3; ++level) {
    const int nxy = static_cast<int>(std::ceil(reach_xy / step_xy));
    const int nth = static_cast<int>(std::ceil(reach_theta / step_theta));
    candidates.resize(0);
    for (int i = -nxy; i <= nxy; ++i)
      for (int j = -nxy; j <= nxy; ++j) {
        const double dx = i * step_xy, dy = j * step_xy;
        if (level == 0 && dx * dx + dy * dy > reach_xy * reach_xy + 1e-12) continue;
        if (!drivable(best.x + dx, best.y + dy)) continue;
        for (int k = -nth; k <= nth; ++k) {
          candidates.x.push_back(best.x + dx);
          candidates.y.push_back(best.y + dy);
          candidates.theta.push_back(world::normalize_angle(best.theta + k * step_theta));
        }
      }
    candidates.log_weight.assign(candidates.x.size(), 0.0);
    laser.log_likelihoods(reading, field, candidates, scores);
    std::size_t arg = 0;
    for (std::size_t i = 1; i < scores.size(); ++i)
      if (scores[i] > scores[arg]) arg = i;  // first of equals: deterministic
    best = candidates.pose(arg);
    reach_xy = step_xy;
    reach_theta = step_theta;
    step_xy /= 4.0;
    step_theta /= 4.0;
  }
  return best;
}


}  // namespace localization
