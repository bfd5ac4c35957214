#include "localization/mcl.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/kld.h"
#include "localization/motion/odometry_model.h"
#include "localization/resampling.h"
#include "localization/sensor/beam_model.h"
#include "localization/sensor/laser_beams.h"
#include "localization/sensor/likelihood_field.h"
#include "localization/sensor/occluded_beams.h"
#include "localization/thread_pool.h"
#include "world/distance_field.h"
#include "world/portable_math.h"
#include "world/random.h"

namespace localization {

namespace {
constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

// The odometry check's scan match: coarse grid steps (metres, radians).
constexpr double kMatchStepXy = 0.1;
constexpr double kMatchStepTheta = 0.05;

// The recent per-beam log marginal's moving average, rate per update.
constexpr double kRecentRate = 0.1;

// splitmix64, for the odometry check's own engine.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// The weighted mean pose of `set`'s first `kept` samples when their
// position spread (root of the summed x and y variances) is below
// `max_spread`: one compact hypothesis. `headings`: headings_of(set), or none.
std::optional<world::Pose2> compact_mean(const ParticleSet& set, std::size_t kept, double max_spread,
                                         const Headings* headings = nullptr) {
  double max_lw = kMinusInf;
  for (std::size_t i = 0; i < kept; ++i) max_lw = std::max(max_lw, set.log_weight[i]);
  if (!std::isfinite(max_lw)) return std::nullopt;
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sc = 0.0, ss = 0.0;
  for_each_exp(
      kept, [&](std::size_t i) { return set.log_weight[i] - max_lw; },
      [&](std::size_t i, double w) {
        const double x = set.x[i], y = set.y[i];
        sw += w;
        sx += w * x;
        sy += w * y;
        sxx += w * x * x;
        syy += w * y * y;
        double s, c;
        heading_sincos(headings, set.theta, i, s, c);
        sc += w * c;
        ss += w * s;
      });
  const double mx = sx / sw, my = sy / sw;
  const double spread = std::sqrt(std::max(0.0, sxx / sw - mx * mx + syy / sw - my * my));
  if (spread >= max_spread) return std::nullopt;
  return world::Pose2(mx, my, std::atan2(ss, sc));
}
}  // namespace



Mcl::Mcl(MclConfig config, std::shared_ptr<const world::OccupancyGrid> map, std::uint64_t seed)
    : config_(std::move(config)), map_(std::move(map)), rng_(seed) {
  validate(config_);
  if (!map_) throw std::invalid_argument("Mcl: no map");
  for (std::size_t i = 0; i < map_->cells().size(); ++i)
    if (map_->cells()[i] == world::OccupancyGrid::kFree) free_cells_.push_back(i);
  if (free_cells_.empty()) throw std::invalid_argument("Mcl: the map has no free cell");
  check_rng_.seed(mix(seed ^ 0x6F646F6D65747279ULL));  // "odometry"
  if (config_.threads > 1) pool_ = std::make_unique<ThreadPool>(config_.threads);
  if (config_.laser_model == "beam")
    beam_ = std::make_unique<BeamModel>(config_.beam, map_, pool_.get());
  else
    likelihood_field_ = std::make_unique<LikelihoodFieldModel>(config_.likelihood_field, *map_);
  // Far enough that a cast jumps through open space (cast_ray skips the
  // clearance less 1.5 cells); the jumps never change its answer.
  constexpr double kClearanceCap = 5.0;
  if (likelihood_field_ && config_.recovery.occlusion_margin > 0.0) {
    const world::DistanceField clearance(*map_, kClearanceCap);
    clearance_caster_ = std::make_unique<world::RayCaster>(*map_, &clearance);  // holds its own copy
  }
}

Mcl::~Mcl() = default;
Mcl::Mcl(Mcl&&) noexcept = default;
Mcl& Mcl::operator=(Mcl&&) noexcept = default;

void Mcl::uniform_pose(double& x, double& y, double& theta) {
  const std::size_t i = free_cells_[world::uniform_index(rng_, free_cells_.size())];
  const int w = map_->width();
  const double res = map_->resolution();
  x = map_->origin().x() + (static_cast<double>(i % w) + world::uniform01(rng_)) * res;
  y = map_->origin().y() + (static_cast<double>(i / w) + world::uniform01(rng_)) * res;
  theta = world::normalize_angle(-M_PI + 2.0 * M_PI * world::uniform01(rng_));
}

void Mcl::start_from_new_particles() {
  particles_.set_uniform_weights();
  initialized_ = true;
  update_pending_ = true;
  weights_changed_ = false;
  recovery_started_ = false;
  collapsed_ = false;
  injected_ = 0;
  heading_cache_valid_ = false;
  linear_weights_valid_ = false;
  recent_valid_ = false;
  tracking_ess_valid_ = false;
}

void Mcl::initialize_global() {
  particles_.resize(config_.max_particles);
  for (std::size_t i = 0; i < particles_.size(); ++i) uniform_pose(particles_.x[i], particles_.y[i], particles_.theta[i]);
  start_from_new_particles();
}

void Mcl::initialize_gaussian(const world::Pose2& mean, const Eigen::Matrix3d& covariance) {
  // Eigen decomposition rather than Cholesky: a zero variance (a known
  // heading, say) is allowed.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  if (eig.info() != Eigen::Success || eig.eigenvalues().minCoeff() < -1e-12)
    throw std::invalid_argument("Mcl::initialize_gaussian: covariance is not symmetric positive semi-definite");
  const Eigen::Matrix3d root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  particles_.resize(config_.max_particles);
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double n0 = world::standard_normal(rng_), n1 = world::standard_normal(rng_);
    const Eigen::Vector3d n(n0, n1, world::standard_normal(rng_));  // in this order on every compiler
    const Eigen::Vector3d d = root * n;
    particles_.x[i] = mean.x + d.x();
    particles_.y[i] = mean.y + d.y();
    particles_.theta[i] = world::normalize_angle(mean.theta + d.z());
  }
  start_from_new_particles();
}

void Mcl::on_odometry(const world::OdometryReading& odom) {
  if (have_odometry_) {
    const world::Pose2 d = odometry_latest_.between(odom.pose);
    odometry_path_xy_ += std::hypot(d.x, d.y);
    odometry_path_theta_ += std::abs(d.theta);
  }
  if (!have_odometry_) odometry_at_update_ = odom.pose;
  odometry_latest_ = odom.pose;
  have_odometry_ = true;
  odometry_history_.add(odom);
}

world::Pose2 Mcl::odometry_since_update() const { return odometry_at_update_.between(odometry_latest_); }

bool Mcl::on_laser(const world::LaserScan& scan) {
  if (!initialized_) initialize_global();
  const world::Pose2 moved = odometry_since_update();
  const bool enough = std::hypot(moved.x, moved.y) >= config_.update_min_d || std::abs(moved.theta) >= config_.update_min_a;
  // Odometry that went back on itself since the update (its path longer
  // than its net travel by update_min_d) may have moved the robot without a
  // net reading: with the odometry check, that updates and is checked too.
  // Travel only: the Intel log's odometry turns back and forth by 0.2-0.5
  // rad between scans in a fifth of them, and a wrong turn shows in the scan.
  // At least the search's coarse step: with update_min_d 0 every update
  // would count (a path is never shorter than its chord).
  const bool reversed = config_.odometry_check.enabled && have_odometry_ &&
                        odometry_path_xy_ - std::hypot(moved.x, moved.y) >= std::max(config_.update_min_d, kMatchStepXy);
  if (!update_pending_ && !enough && !reversed) return false;
  if (weights_changed_) resample();
  heading_cache_valid_ = false;
  linear_weights_valid_ = false;
  const bool check = have_odometry_ && config_.odometry_check.enabled;
  if (check) before_motion_ = particles_;
  if (have_odometry_) {
    OdometryMotionModel motion(config_.motion);
    motion.set_motion(OdometryMotionModel::decompose(odometry_at_update_, odometry_latest_));
    motion.sample(particles_.x.data(), particles_.y.data(), particles_.theta.data(), particles_.size(), rng_);
    odometry_at_update_ = odometry_latest_;
  }
  sensor_update(scan, check, reversed);
  odometry_path_xy_ = odometry_path_theta_ = 0.0;
  update_pending_ = false;
  ++updates_;
  return true;
}

void Mcl::scan_log_likelihoods(const ParticleSet& set, std::vector<double>& out_values) {
  out_values.resize(set.size());
  double* out = out_values.data();
  if (beam_) {
    beam_->log_likelihoods(set, out);  // casts the ray-table rows the particles need first, on the pool
    return;
  }
  // The filter's own particles: their headings serve the estimate after.
  const Headings* headings = &set == &particles_ ? &summary_.headings(particles_) : nullptr;
  std::function<void(std::size_t, std::size_t)> chunk = [&](std::size_t b, std::size_t e) {
    likelihood_field_->log_likelihoods(set, b, e, out + b, headings);
  };
  if (pool_)
    pool_->parallel_for(set.size(), chunk);
  else
    chunk(0, set.size());
}

void Mcl::sensor_update(const world::LaserScan& scan, bool check, bool reversed) {
  std::size_t beams = 0;
  if (beam_) {
    beam_->set_scan(scan);
    beams = beam_->beam_count();
  } else {
    likelihood_field_->set_scan(scan);
    beams = likelihood_field_->beam_count();
  }
  last_beam_count_ = beams;
  tracked_mean_valid_ = false;  // the particles moved
  if (likelihood_field_) likelihood_field_->use_tracking_field(false);
  tracking_field_weighs_ = precise_track_ = false;
  if (beams == 0) return;  // nothing to weigh by (every reading invalid or at max range)
  if (likelihood_field_ && likelihood_field_->has_tracking_field())
    choose_field(beams);
  else
    scan_log_likelihoods(particles_, log_likelihoods_);
  // The untempered marginal feeds the recovery averages; the tempered
  // likelihoods the weights.
  // The joint's effective sample size, while it is the one choose_field sized.
  std::optional<double> joint_ess;
  std::vector<double> joint;
  double log_marginal;
  if (tracking_field_weighs_ && tracking_sums_.valid) {
    joint.swap(tracking_sums_.joint);  // the tracking field's, which weighs
    log_marginal = tracking_sums_.log_total;
    joint_ess = tracking_sums_.ess;
    tracking_sums_.valid = false;
  } else {
    joint.resize(particles_.size());
    for (std::size_t i = 0; i < joint.size(); ++i) joint[i] = particles_.log_weight[i] + log_likelihoods_[i];
    log_marginal = log_sum_exp(joint);
  }
  // Classified at the pose the motion predicts (the moved samples under the
  // old weights): occlusion there is no evidence against the odometry or
  // the track; a wrong prediction shows in the beams that are not short.
  double unoccluded = alarm_log_per_beam(scan, joint, log_marginal, beams, true);
  if (check && check_odometry(scan, reversed, beams, joint, log_marginal)) {
    unoccluded = alarm_log_per_beam(scan, joint, log_marginal, beams, false);
    joint_ess.reset();  // the joint of the matched motion now
  }
  if (last_occluded_beams_ > 0) ++occluded_updates_;
  if (!std::isfinite(log_marginal)) {
    reweigh(log_likelihoods_);  // records the collapse
    return;
  }
  const bool exponent_one = config_.laser_likelihood_exponent == 1.0;
  if (!exponent_one)
    for (double& l : log_likelihoods_) l *= config_.laser_likelihood_exponent;
  last_tempering_ = 1.0;
  // Clustering costs more than the size check: only when tempering would act.
  // With the exponent 1 the weights it sizes are `joint`, whose total is
  // log_marginal (the same sums as tempered_effective_sample_size's).
  const double fraction = config_.tempering_min_ess_fraction;
  if (fraction > 0.0 &&
      (exponent_one ? (joint_ess ? *joint_ess : effective_sample_size_of(joint, log_marginal))
                    : tempered_effective_sample_size(particles_.log_weight, log_likelihoods_, 1.0)) <
          fraction * particles_.size() &&
      (!tracking_one_hypothesis() || injected_samples_win(joint)))
    last_tempering_ = tempering_factor(particles_.log_weight, log_likelihoods_, fraction);
  if (last_tempering_ < 1.0)
    for (double& l : log_likelihoods_) l *= last_tempering_;
  if (exponent_one && last_tempering_ == 1.0) {
    // The new log-weights are `joint` and their total log_marginal (finite
    // here): reweigh's sums, done already.
    take_log_weights(joint, log_marginal);
  } else if (reweigh(log_likelihoods_) == kMinusInf) {
    return;
  }
  // Augmented MCL on the per-beam geometric mean of the marginal, so that a
  // scan with fewer valid beams does not look like a kidnapping.
  const double log_w_avg = log_marginal / static_cast<double>(beams);
  if (!recent_valid_) {
    log_w_recent_ = log_w_avg;
    recent_valid_ = true;
  } else {
    log_w_recent_ += kRecentRate * (log_w_avg - log_w_recent_);
  }
  const RecoveryParams& r = config_.recovery;
  if (r.alpha_slow > 0.0 && r.alpha_fast > 0.0) {
    if (!recovery_started_) {
      log_w_slow_ = log_w_fast_ = unoccluded;
      recovery_started_ = true;
    } else {
      log_w_slow_ = log_add_exp(std::log1p(-r.alpha_slow) + log_w_slow_, std::log(r.alpha_slow) + unoccluded);
      log_w_fast_ = log_add_exp(std::log1p(-r.alpha_fast) + log_w_fast_, std::log(r.alpha_fast) + unoccluded);
    }
  }
}

void Mcl::choose_field(std::size_t beams) {
  const std::size_t n = particles_.size();
  log_likelihoods_.resize(n);
  other_field_log_likelihoods_.resize(n);
  double* out = log_likelihoods_.data();
  double* tracking = other_field_log_likelihoods_.data();
  const Headings* headings = &summary_.headings(particles_);
  const auto chunk = [&](std::size_t b, std::size_t e) {
    likelihood_field_->log_likelihoods(particles_, b, e, out + b, tracking + b, headings);
  };
  if (pool_)
    pool_->parallel_for(n, chunk);
  else
    chunk(0, n);
  // A precise track: one compact hypothesis of the tracked samples whose
  // tracking-field weights, on average over the recent updates that could
  // use it, keep tracking_min_ess_fraction of them effective. A likelihood
  // narrower than the motion spreads the samples leaves a handful carrying
  // all the weight (Intel log: 0.1-2% of them, against 10-36% on the UoB
  // bag and 5-24% in the simulated office).
  const bool compact = tracked_mean().has_value();
  tracking_sums_.valid = false;
  if (compact && injected_ == 0) {
    // tempered_effective_sample_size(log_weight, tracking, 1.0), its sums kept.
    JointSums& t = tracking_sums_;
    t.joint.resize(n);
    for (std::size_t i = 0; i < n; ++i) t.joint[i] = particles_.log_weight[i] + other_field_log_likelihoods_[i];
    t.log_total = log_sum_exp(t.joint);
    t.ess = effective_sample_size_of(t.joint, t.log_total);
    t.valid = true;
    const double ess = t.ess / static_cast<double>(n);
    tracking_ess_average_ = tracking_ess_valid_ ? tracking_ess_average_ + kRecentRate * (ess - tracking_ess_average_) : ess;
    tracking_ess_valid_ = true;
  }
  precise_track_ = compact && tracking_ess_valid_ &&
                   tracking_ess_average_ >= config_.likelihood_field.tracking_min_ess_fraction;
  // It weighs only when no uniform samples were just injected: a recovery
  // weighs them by the default field, which reaches a sample 0.2-0.3 m off
  // (office_kidnap seeds 1-8, the tracking field weighing during recovery
  // too: recovered 16.2-34.1 s after the kidnapping, against 11.1-19.8 s;
  // localization/README.md).
  const bool use = precise_track_ && injected_ == 0;
  if (use != recent_on_tracking_field_) {
    // The odometry check's recent level is of the weighing field's
    // marginals: carried to the other field's scale by the two marginals of
    // this scan under the same weights, so the switch alone starts no check.
    std::vector<double> by_default(n), by_tracking(n);
    for (std::size_t i = 0; i < n; ++i) {
      by_default[i] = particles_.log_weight[i] + log_likelihoods_[i];
      by_tracking[i] = particles_.log_weight[i] + other_field_log_likelihoods_[i];
    }
    const double shift = (log_sum_exp(by_tracking) - log_sum_exp(by_default)) / static_cast<double>(beams);
    if (std::isfinite(shift)) log_w_recent_ += use ? shift : -shift;
    recent_on_tracking_field_ = use;
  }
  likelihood_field_->use_tracking_field(use);
  tracking_field_weighs_ = use;
  if (use) {
    log_likelihoods_.swap(other_field_log_likelihoods_);  // the other one now holds the default field's
    ++tracking_field_updates_;
  }
}

double Mcl::alarm_log_per_beam(const world::LaserScan& scan, const std::vector<double>& joint, double log_marginal,
                               std::size_t beams, bool default_values_current) {
  if (!tracking_field_weighs_) return unoccluded_log_per_beam(scan, joint, log_marginal, beams);
  // Augmented MCL reads the default field whichever weighs: one scale for
  // its long-term average (rate 0.001, a thousand updates to forget), and
  // the scale its kidnapping figures were measured on.
  likelihood_field_->use_tracking_field(false);
  if (!default_values_current) scan_log_likelihoods(particles_, other_field_log_likelihoods_);
  std::vector<double> by_default(particles_.size());
  for (std::size_t i = 0; i < by_default.size(); ++i)
    by_default[i] = particles_.log_weight[i] + other_field_log_likelihoods_[i];
  const double per_beam = unoccluded_log_per_beam(scan, by_default, log_sum_exp(by_default), beams);
  likelihood_field_->use_tracking_field(true);
  return per_beam;
}

double Mcl::unoccluded_log_per_beam(const world::LaserScan& scan, const std::vector<double>& joint, double log_marginal,
                                    std::size_t beams) {
  last_occluded_beams_ = 0;
  const double all = log_marginal / static_cast<double>(beams);
  if (!clearance_caster_ || !std::isfinite(log_marginal)) return all;
  // With a tracking field, only on a precise track (choose_field): a beam
  // 0.3 m short at 5 m is short only at a mean the scan pins down (on the
  // Intel log, whose track is never precise, the rule moved the p95 error
  // from 13.3 to 13.9 cm).
  if (likelihood_field_->has_tracking_field() && !precise_track_) return all;
  // Only around one compact hypothesis (the tracked samples, not the
  // uniform ones just injected): lost, there is no pose to ask the map from.
  const std::optional<world::Pose2> tracked = tracked_mean();
  if (!tracked) return all;
  const LikelihoodFieldParams& lf = config_.likelihood_field;
  const std::vector<ClassifiedBeam> classes =
      classify_beams(*clearance_caster_, scan, *tracked, lf.max_beams, effective_max_range(scan, lf.max_range),
                     config_.recovery.occlusion_margin);
  const std::size_t n_short = count_fit(classes, BeamFit::kShort);
  // All short is no pose's evidence either way (a wall of people, a wrong
  // pose facing a wall): the whole scan counts.
  if (n_short == 0 || n_short >= beams) return all;
  occluded_classes_ = classes;
  last_occluded_beams_ = n_short;
  const double log_rest = unoccluded_log_marginal(scan, keep_only(scan, classes, BeamFit::kShort), particles_, joint);
  if (!std::isfinite(log_rest)) {
    last_occluded_beams_ = 0;
    return all;
  }
  return log_rest / static_cast<double>(beams - n_short);
}

double Mcl::unoccluded_log_marginal(const world::LaserScan& scan, const world::LaserScan& occluded, const ParticleSet& set,
                                    const std::vector<double>& set_joint) {
  // The short beams' share of each sample's log-likelihood, taken out of
  // the joint: the marginal of the other beams under the same weights.
  likelihood_field_->set_scan(occluded);
  std::vector<double> short_part;
  scan_log_likelihoods(set, short_part);
  likelihood_field_->set_scan(scan);
  std::vector<double> rest(set_joint.size());
  for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = set_joint[i] - short_part[i];
  return log_sum_exp(rest);
}

bool Mcl::check_odometry(const world::LaserScan& scan, bool reversed, std::size_t beams, std::vector<double>& joint,
                         double& log_marginal) {
  const OdometryCheckParams& p = config_.odometry_check;
  const double n_beams = static_cast<double>(beams);
  // A scan that the moved particles explain much worse than the recent ones
  // starts a check (a collapse, -inf, does too), and so does odometry that
  // went back on itself: in a corridor a wrong motion along it costs the
  // scan little.
  if (!recent_valid_) return false;
  if (!reversed && log_marginal / n_beams >= log_w_recent_ - p.trigger_drop) return false;
  // The estimate before the motion, from the tracked samples (not the
  // uniform ones the last resampling injected): one compact hypothesis, or
  // no check (there is no "previous estimate" to search around).
  const std::size_t kept = before_motion_.size() - std::min(injected_, before_motion_.size());
  if (kept == 0) return false;
  const std::optional<world::Pose2> compact = compact_mean(before_motion_, kept, config_.tempering_min_spread);
  if (!compact) return false;
  ++odometry_checks_;
  const world::Pose2 previous = *compact;
  const world::Pose2 best = match_scan(previous, odometry_path_xy_ + p.margin_xy,
                                       std::min(M_PI, odometry_path_theta_ + p.margin_theta));
  const world::Pose2 matched = previous.between(best);
  // The two motions are compared on equal terms: every sample moved by the
  // matched motion with the motion model's noise for it, as the odometry's
  // motion was (a sharper set would win every comparison by being sharp).
  auto marginal_of = [&](const ParticleSet& set, std::vector<double>& likelihoods, std::vector<double>& set_joint) {
    scan_log_likelihoods(set, likelihoods);
    set_joint.resize(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) set_joint[i] = set.log_weight[i] + likelihoods[i];
    return log_sum_exp(set_joint);
  };
  ParticleSet hypothesis = before_motion_;
  OdometryMotionModel motion(config_.motion);
  motion.set_motion(OdometryMotionModel::decompose(previous, best));
  motion.sample(hypothesis.x.data(), hypothesis.y.data(), hypothesis.theta.data(), hypothesis.size(), check_rng_);
  std::vector<double> likelihoods, hypothesis_joint;
  double hypothesis_marginal = marginal_of(hypothesis, likelihoods, hypothesis_joint);
  // Taken when it explains the scan as the recent scans were explained (a
  // kidnapping leaves nothing near the old estimate that does) and beats
  // the odometry by the prior odds of a fault.
  const bool explains = hypothesis_marginal / n_beams >= log_w_recent_ - p.accept_drop;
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
  if (last_occluded_beams_ > 0) {
    const LikelihoodFieldParams& lf = config_.likelihood_field;
    std::vector<ClassifiedBeam> both = occluded_classes_;
    const std::vector<ClassifiedBeam> at_match =
        classify_beams(*clearance_caster_, scan, best, lf.max_beams, effective_max_range(scan, lf.max_range),
                       config_.recovery.occlusion_margin);
    for (std::size_t k = 0; k < both.size() && k < at_match.size(); ++k)
      if (at_match[k].fit != BeamFit::kShort) both[k].fit = BeamFit::kAsMapped;
    const std::size_t n_both = count_fit(both, BeamFit::kShort);
    if (n_both > 0 && n_both < beams) {
      const world::LaserScan occluded = keep_only(scan, both, BeamFit::kShort);
      odometry_rest = unoccluded_log_marginal(scan, occluded, particles_, joint);
      hypothesis_rest = unoccluded_log_marginal(scan, occluded, hypothesis, hypothesis_joint);
      rest_beams = beams - n_both;
    }
  }
  const bool better = !std::isfinite(log_marginal) ||
                      (hypothesis_rest - odometry_rest >= p.min_log_ratio &&
                       (hypothesis_rest - odometry_rest) / static_cast<double>(rest_beams) >= p.trigger_drop);
  if (!explains || !better) return false;
  // Taken, the samples are drawn around the match with half the search's
  // coarse step (what the match is sure of), not with the motion model's
  // noise for a motion the odometry did not measure (on the Intel log's 2 m
  // between scans 0.6 m and 0.6 rad: in a corridor the scan then settled on
  // a heading 14 degrees off).
  for (std::size_t i = 0; i < hypothesis.size(); ++i) {
    const world::Pose2 moved = before_motion_.pose(i).compose(matched);
    hypothesis.x[i] = moved.x + 0.5 * kMatchStepXy * world::standard_normal(check_rng_);
    hypothesis.y[i] = moved.y + 0.5 * kMatchStepXy * world::standard_normal(check_rng_);
    hypothesis.theta[i] = world::normalize_angle(moved.theta + 0.5 * kMatchStepTheta * world::standard_normal(check_rng_));
  }
  hypothesis_marginal = marginal_of(hypothesis, likelihoods, hypothesis_joint);
  particles_ = std::move(hypothesis);
  tracked_mean_valid_ = false;
  log_likelihoods_.swap(likelihoods);
  joint.swap(hypothesis_joint);
  log_marginal = hypothesis_marginal;
  ++odometry_rejections_;
  return true;
}

world::Pose2 Mcl::match_scan(const world::Pose2& centre, double radius_xy, double radius_theta) {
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
    scan_log_likelihoods(candidates, scores);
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

bool Mcl::injected_samples_win(const std::vector<double>& joint) const {
  // One scan that hands most of the weight to fresh uniform samples is no
  // proof that the tracked cluster is lost: on the Intel log a scan at
  // 2262.85 s (7 of 60 beams > 0.4 m off the map at the true pose) gave one
  // random pose 7 m away all the weight. Tempered, both keep weight and the
  // next scans decide; after a kidnapping the weight still moves in a few.
  if (injected_ == 0) return false;
  const std::size_t kept = joint.size() - injected_;
  const std::vector<double> tracked(joint.begin(), joint.begin() + static_cast<std::ptrdiff_t>(kept));
  const std::vector<double> injected(joint.begin() + static_cast<std::ptrdiff_t>(kept), joint.end());
  return log_sum_exp(injected) > log_sum_exp(tracked);
}

bool Mcl::tracking_one_hypothesis() const {
  constexpr double kConvergedClusterWeight = 0.9;
  // The uniform samples the last resampling injected are exploration, not
  // hypotheses: counted, they switched tempering on whenever augmented MCL
  // fired, and on the Intel log it fires on ordinary scans (the per-beam
  // likelihood varies from room to room), flattening the weights of a
  // well-tracked cluster for hundreds of scans.
  const std::size_t kept = particles_.size() - injected_;
  if (kept == 0) return false;
  // The kept samples' weights normalised among themselves: the values of
  // ParticleSet::normalize and weights() on a copy of them.
  std::vector<double> w(particles_.log_weight.begin(), particles_.log_weight.begin() + static_cast<std::ptrdiff_t>(kept));
  const double total = log_sum_exp(w);
  if (!std::isfinite(total)) return false;
  for (double& l : w) l = std::isnan(l) ? kMinusInf : l - total;
  world::portable_exp(w.data(), kept, w.data());
  const double bin_xy = config_.cluster_bin_size_xy, bin_theta = config_.cluster_bin_size_theta;
  HeaviestCluster c;
  if (injected_ == 0) {
    // All of particles_' poses, which the estimate after this update groups
    // again: grouped once (summary_).
    c = heaviest_cluster(particles_, w, summary_.members(particles_, bin_xy, bin_theta));
  } else {
    ParticleSet hypotheses;
    hypotheses.x.assign(particles_.x.begin(), particles_.x.begin() + static_cast<std::ptrdiff_t>(kept));
    hypotheses.y.assign(particles_.y.begin(), particles_.y.begin() + static_cast<std::ptrdiff_t>(kept));
    hypotheses.theta.assign(particles_.theta.begin(), particles_.theta.begin() + static_cast<std::ptrdiff_t>(kept));
    hypotheses.log_weight.assign(kept, 0.0);  // unread: the grouping reads the poses
    c = heaviest_cluster(hypotheses, w, cluster_members(hypotheses, bin_xy, bin_theta));
  }
  if (c.weight < kConvergedClusterWeight) return false;
  return std::sqrt(std::max(0.0, c.position_variance)) < config_.tempering_min_spread;
}

const std::optional<world::Pose2>& Mcl::tracked_mean() {
  if (!tracked_mean_valid_) {
    const std::size_t kept = particles_.size() - std::min(injected_, particles_.size());
    tracked_mean_ = compact_mean(particles_, kept, config_.tempering_min_spread, &summary_.headings(particles_));
    tracked_mean_valid_ = true;
  }
  return tracked_mean_;
}

double Mcl::reweigh(const std::vector<double>& log_likelihoods) {
  // The marginal sum_i w_i L_i: log_sum_exp of the new log-weights (the old
  // ones are normalised).
  std::vector<double>& lw = particles_.log_weight;
  std::vector<double> updated(lw.size());
  for (std::size_t i = 0; i < lw.size(); ++i) updated[i] = lw[i] + log_likelihoods[i];
  const double log_marginal = log_sum_exp(updated);
  if (!std::isfinite(log_marginal)) {
    // Collapse: no particle explains the measurement. Keep the old weights
    // and let the next resampling start over from uniform samples.
    ++collapses_;
    collapsed_ = true;
    weights_changed_ = true;
    return kMinusInf;
  }
  take_log_weights(updated, log_marginal);
  return log_marginal;
}

void Mcl::take_log_weights(std::vector<double>& updated, double log_total) {
  particles_.log_weight.swap(updated);
  particles_.subtract_log_total(log_total);  // normalize() without summing again
  weights_changed_ = true;
  linear_weights_valid_ = false;
}

void Mcl::apply_log_likelihood(const std::function<double(const world::Pose2&)>& log_likelihood) {
  if (!initialized_) initialize_global();
  log_likelihoods_.resize(particles_.size());
  // Evaluated where each particle is now: moved by the odometry since the last update.
  const world::Pose2 since = odometry_since_update();
  for (std::size_t i = 0; i < particles_.size(); ++i) log_likelihoods_[i] = log_likelihood(particles_.pose(i).compose(since));
  reweigh(log_likelihoods_);
}

double Mcl::random_sample_probability() const {
  if (collapsed_) return 1.0;
  double p = 0.0;
  if (recovery_started_) p = std::max(0.0, 1.0 - std::exp(log_w_fast_ - log_w_slow_));
  return 1.0 - (1.0 - p) * (1.0 - config_.recovery.random_fraction);
}

void Mcl::resample() {
  weights_changed_ = false;
  const double random_probability = random_sample_probability();
  collapsed_ = false;
  injected_ = 0;
  if (config_.selective_resampling && random_probability == 0.0 &&
      !needs_resampling(effective_sample_size(), particles_.size(), config_.selective_resampling_fraction))
    return;
  const double offset = world::uniform01(rng_);
  const double rounding = world::uniform01(rng_);
  const std::vector<double>& w = summary_.weights(particles_);  // the last scan's bookkeeping had them
  auto random_count = [&](std::size_t n) {
    return std::min(n, static_cast<std::size_t>(std::floor(random_probability * static_cast<double>(n) + rounding)));
  };
  std::size_t count = config_.kld.enabled ? config_.min_particles : particles_.size();
  std::vector<std::size_t> drawn;
  if (config_.kld.enabled) {
    // Grow the count until it covers the KLD bound of the bins its own draw
    // occupies (uniform samples each count as a new bin). The last draw is
    // the one kept.
    BinCounter bins(config_.kld.bin_size_xy, config_.kld.bin_size_theta);
    for (;;) {
      const std::size_t randoms = random_count(count);
      bins.clear();
      drawn = low_variance_indices(w, count - randoms, offset);
      for (std::size_t i : drawn) bins.add(particles_.x[i], particles_.y[i], particles_.theta[i]);
      const double bound = kld_sample_bound(bins.count() + randoms, config_.kld.error, config_.kld.quantile);
      const std::size_t needed = static_cast<std::size_t>(std::min<double>(
          static_cast<double>(config_.max_particles), std::max<double>(static_cast<double>(config_.min_particles), std::ceil(bound))));
      if (needed <= count) break;
      count = needed;
    }
  } else {
    drawn = low_variance_indices(w, count - random_count(count), offset);
  }
  ParticleSet next;
  next.resize(count);
  for (std::size_t k = 0; k < drawn.size(); ++k) {
    next.x[k] = particles_.x[drawn[k]];
    next.y[k] = particles_.y[drawn[k]];
    next.theta[k] = particles_.theta[drawn[k]];
  }
  for (std::size_t k = drawn.size(); k < count; ++k) uniform_pose(next.x[k], next.y[k], next.theta[k]);
  injected_ = count - drawn.size();
  next.set_uniform_weights();
  particles_ = std::move(next);
}

double Mcl::setup_seconds() const { return beam_ ? beam_->setup_seconds() : 0.0; }

Estimate Mcl::estimate() const {
  Estimate e = summary_.estimate(particles_, config_.cluster_bin_size_xy, config_.cluster_bin_size_theta);
  const world::Pose2 since = odometry_since_update();
  for (Cluster& c : e.clusters) c.mean = c.mean.compose(since);
  if (!e.clusters.empty()) e.pose = e.clusters.front().mean;
  return e;
}

double Mcl::mean_sample_distance(const Eigen::Vector2d& reference) const {
  return summary_.mean_sample_distance(particles_, odometry_since_update(), reference);
}

}  // namespace localization
