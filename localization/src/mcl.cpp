#include "localization/mcl.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/motion/odometry_model.h"
#include "localization/thread_pool.h"

namespace localization {

namespace {

MclConfig validated(MclConfig config) {
  validate(config);
  return config;
}

std::optional<double> selective_fraction(const MclConfig& c) {
  return c.selective_resampling ? std::optional<double>(c.selective_resampling_fraction) : std::nullopt;
}

}  // namespace

Mcl::Mcl(MclConfig config, std::shared_ptr<const world::OccupancyGrid> map, std::uint64_t seed)
    : config_(validated(std::move(config))),
      free_space_(map),
      rng_(seed),
      pool_(config_.threads > 1 ? std::make_unique<ThreadPool>(config_.threads) : nullptr),
      laser_(make_laser_model(config_, map, pool_.get())),
      odometry_check_(config_.odometry_check, config_.motion, config_.tempering_min_spread, seed),
      tempering_(config_),
      recovery_(config_.recovery),
      resampler_(selective_fraction(config_), SampleSize(config_.kld, config_.min_particles, config_.max_particles)) {
  if (laser_->has_tracking_field()) tracking_field_.emplace(config_.likelihood_field.tracking_min_ess_fraction);
  if (config_.laser_model != "beam" && config_.recovery.occlusion_margin > 0.0)
    occlusion_.emplace(*map, config_.likelihood_field, config_.recovery.occlusion_margin);
}

Mcl::~Mcl() = default;
Mcl::Mcl(Mcl&&) noexcept = default;
Mcl& Mcl::operator=(Mcl&&) noexcept = default;

void Mcl::start(ParticleSet poses) {
  belief_.start(std::move(poses));
  update_pending_ = true;
  recovery_.restart();
  odometry_check_.restart();
  if (tracking_field_) tracking_field_->restart();
}

void Mcl::initialize_global() {
  ParticleSet p;
  p.resize(config_.max_particles);
  for (std::size_t i = 0; i < p.size(); ++i) free_space_.uniform_pose(rng_, p.x[i], p.y[i], p.theta[i]);
  start(std::move(p));
}

void Mcl::initialize_gaussian(const world::Pose2& mean, const Eigen::Matrix3d& covariance) {
  // Eigen decomposition rather than Cholesky: a zero variance (a known
  // heading, say) is allowed.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(covariance);
  if (eig.info() != Eigen::Success || eig.eigenvalues().minCoeff() < -1e-12)
    throw std::invalid_argument("Mcl::initialize_gaussian: covariance is not symmetric positive semi-definite");
  const Eigen::Matrix3d root = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  ParticleSet p;
  p.resize(config_.max_particles);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double n0 = world::standard_normal(rng_), n1 = world::standard_normal(rng_);
    const Eigen::Vector3d n(n0, n1, world::standard_normal(rng_));  // in this order on every compiler
    const Eigen::Vector3d d = root * n;
    p.x[i] = mean.x + d.x();
    p.y[i] = mean.y + d.y();
    p.theta[i] = world::normalize_angle(mean.theta + d.z());
  }
  start(std::move(p));
}

bool Mcl::on_laser(const world::LaserScan& scan) {
  if (belief_.size() == 0) initialize_global();
  const world::Pose2 moved = odometry_.since_update();
  const bool enough = std::hypot(moved.x, moved.y) >= config_.update_min_d || std::abs(moved.theta) >= config_.update_min_a;
  // Odometry that went back on itself since the update (its path longer
  // than its net travel by update_min_d) may have moved the robot without a
  // net reading: with the odometry check, that updates and is checked too.
  // Travel only: the Intel log's odometry turns back and forth by 0.2-0.5
  // rad between scans in a fifth of them, and a wrong turn shows in the scan.
  // At least the search's coarse step: with update_min_d 0 every update
  // would count (a path is never shorter than its chord).
  const bool reversed = config_.odometry_check.enabled && odometry_.any() &&
                        odometry_.path_xy() - std::hypot(moved.x, moved.y) >=
                            std::max(config_.update_min_d, OdometryCheck::kMatchStepXy);
  if (!update_pending_ && !enough && !reversed) return false;
  if (belief_.weighed_since_resampling())
    resampler_.resample(belief_, recovery_.random_sample_probability(belief_.collapsed()), rng_, free_space_);
  ParticleSet& particles = belief_.move();
  const bool check = odometry_.any() && config_.odometry_check.enabled;
  if (check) odometry_check_.remember(particles);
  const std::optional<OdometryTrack::Motion> motion = odometry_.take_motion();
  if (motion) {
    const OdometryMotion m = OdometryMotionModel(config_.motion)(OdometryMotionModel::decompose(motion->from, motion->to));
    m.sample(particles.x.data(), particles.y.data(), particles.theta.data(), particles.size(), rng_);
  }
  sensor_update(scan, check ? motion : std::optional<OdometryTrack::Motion>(), reversed);
  update_pending_ = false;
  ++updates_;
  return true;
}

std::optional<world::Pose2> Mcl::tracked_mean() const {
  const ParticleSet& p = belief_.particles();
  return compact_mean(p, belief_.tracked(), config_.tempering_min_spread, &belief_.summary().headings(p));
}

void Mcl::sensor_update(const world::LaserScan& scan, const std::optional<OdometryTrack::Motion>& check, bool reversed) {
  const LaserReading reading = laser_->read(scan);
  const std::size_t beams = reading.beams;
  last_beam_count_ = beams;
  last_field_ = Field::kDefault;
  if (beams == 0) return;  // nothing to weigh by (every reading invalid or at max range)
  // The tracked samples' compact mean, as the field choice and the
  // occlusion rule read it (computed once for these particles).
  std::optional<world::Pose2> tracked = tracking_field_ || occlusion_ ? tracked_mean() : std::nullopt;
  FieldChoice choice;
  if (tracking_field_) {
    choice = tracking_field_->choose(*laser_, reading, belief_, tracked.has_value(), log_likelihoods_,
                                     other_log_likelihoods_);
    // The odometry check's recent level is of the weighing field's
    // marginals: carried to the other field's scale, so the switch alone starts no check.
    if (choice.scale_shift) odometry_check_.shift_recent(*choice.scale_shift);
  } else {
    laser_->log_likelihoods(reading, Field::kDefault, belief_.particles(), log_likelihoods_, &belief_.summary());
  }
  last_field_ = choice.field;
  // The untempered marginal feeds the recovery averages; the tempered
  // likelihoods the weights.
  // The joint's effective sample size, while it is the one the choice sized.
  std::optional<double> joint_ess;
  std::vector<double> joint;
  double log_marginal;
  if (choice.tracking_sums) {
    joint.swap(choice.tracking_sums->joint);  // the tracking field's, which weighs
    log_marginal = choice.tracking_sums->log_total;
    joint_ess = choice.tracking_sums->ess;
  } else {
    const ParticleSet& p = belief_.particles();
    joint.resize(p.size());
    for (std::size_t i = 0; i < joint.size(); ++i) joint[i] = p.log_weight[i] + log_likelihoods_[i];
    log_marginal = log_sum_exp(joint);
  }
  // Classified at the pose the motion predicts (the moved samples under the
  // old weights): occlusion there is no evidence against the odometry or
  // the track; a wrong prediction shows in the beams that are not short.
  double unoccluded = alarm_log_per_beam(scan, reading, choice, joint, log_marginal, tracked, &other_log_likelihoods_);
  if (check) {
    std::optional<OdometryCheck::Replacement> r = odometry_check_.check(
        *laser_, reading, choice.field, scan, reversed, belief_.particles(), belief_.injected(), joint, log_marginal,
        check->path_xy, check->path_theta, occlusion_ ? &*occlusion_ : nullptr);
    if (r) {
      belief_.move() = std::move(r->particles);
      log_likelihoods_.swap(r->log_likelihoods);
      joint.swap(r->joint);
      log_marginal = r->log_marginal;
      if (occlusion_) tracked = tracked_mean();
      unoccluded = alarm_log_per_beam(scan, reading, choice, joint, log_marginal, tracked, nullptr);
      joint_ess.reset();  // the joint of the matched motion now
    }
  }
  if (last_occluded_beam_count() > 0) ++occluded_updates_;
  if (!std::isfinite(log_marginal)) {
    belief_.reweigh(log_likelihoods_);  // records the collapse
    return;
  }
  const bool exponent_one = config_.laser_likelihood_exponent == 1.0;
  if (!exponent_one)
    for (double& l : log_likelihoods_) l *= config_.laser_likelihood_exponent;
  last_tempering_ = tempering_.factor(belief_, log_likelihoods_, joint, log_marginal, joint_ess, exponent_one);
  if (last_tempering_ < 1.0)
    for (double& l : log_likelihoods_) l *= last_tempering_;
  if (exponent_one && last_tempering_ == 1.0) {
    // The new log-weights are `joint` and their total log_marginal (finite
    // here): reweigh's sums, done already.
    belief_.take_log_weights(joint, log_marginal);
  } else if (belief_.reweigh(log_likelihoods_) == -std::numeric_limits<double>::infinity()) {
    return;
  }
  // Augmented MCL on the per-beam geometric mean of the marginal, so that a
  // scan with fewer valid beams does not look like a kidnapping.
  odometry_check_.record(log_marginal / static_cast<double>(beams));
  recovery_.update(unoccluded);
}

double Mcl::alarm_log_per_beam(const world::LaserScan& scan, const LaserReading& reading, const FieldChoice& choice,
                               const std::vector<double>& joint, double log_marginal,
                               const std::optional<world::Pose2>& tracked, const std::vector<double>* default_values) {
  const ParticleSet& p = belief_.particles();
  const auto unoccluded = [&](const std::vector<double>& by_default, double log_total) {
    if (!occlusion_) return log_total / static_cast<double>(reading.beams);
    // With a tracking field, only on a precise track: a beam 0.3 m short at
    // 5 m is short only at a mean the scan pins down (on the Intel log,
    // whose track is never precise, the rule moved the p95 error from 13.3
    // to 13.9 cm). Only around one compact hypothesis (the tracked samples,
    // not the uniform ones just injected): lost, there is no pose to ask the map from.
    const bool applies = !tracking_field_ || choice.precise_track;
    return occlusion_->log_per_beam(*laser_, Field::kDefault, scan, p, &belief_.summary(), by_default, log_total,
                                    reading.beams, applies ? tracked : std::nullopt);
  };
  if (choice.field == Field::kDefault) return unoccluded(joint, log_marginal);
  // Augmented MCL reads the default field whichever weighs: one scale for
  // its long-term average (rate 0.001, a thousand updates to forget), and
  // the scale its kidnapping figures were measured on.
  std::vector<double> computed;
  if (!default_values) {
    laser_->log_likelihoods(reading, Field::kDefault, p, computed, &belief_.summary());
    default_values = &computed;
  }
  std::vector<double> by_default(p.size());
  for (std::size_t i = 0; i < by_default.size(); ++i) by_default[i] = p.log_weight[i] + (*default_values)[i];
  return unoccluded(by_default, log_sum_exp(by_default));
}

bool Mcl::apply_detection(const DetectionModel& model, const DetectionObservation& detection) {
  return weigh(CameraDetection{detection.stamp, model(detection)}).has_value();  // the model validates first
}

bool Mcl::apply_detection(const DetectionModel& model, const DetectionObservation& detection,
                          const DetectionResetting& resetting) {
  if (!(resetting.below > 0.0 && resetting.below <= 1.0) || !(resetting.share > 0.0 && resetting.share < 1.0))
    throw std::invalid_argument("Mcl: detection resetting needs below in (0, 1] and share in (0, 1)");
  const std::optional<double> inlier = weigh(CameraDetection{detection.stamp, model(detection)});
  if (!inlier) return false;
  if (*inlier < resetting.below)
    resetting_.reset(belief_, rng_, free_space_.map(), detection, resetting.share, *motion_to(detection.stamp));
  return true;
}

bool Mcl::apply_robot_detection(const RobotDetection& detection, const DetectionObservation& reset_from,
                                const DetectionResetting& resetting) {
  if (!(resetting.below > 0.0 && resetting.below <= 1.0) || !(resetting.share > 0.0 && resetting.share < 1.0))
    throw std::invalid_argument("Mcl: detection resetting needs below in (0, 1] and share in (0, 1)");
  const std::optional<double> inlier = weigh(detection);
  if (!inlier) return false;
  if (*inlier < resetting.below)
    resetting_.reset(belief_, rng_, free_space_.map(), reset_from, resetting.share, *motion_to(detection.stamp));
  return true;
}

Estimate Mcl::estimate() const {
  const ParticleSet& p = belief_.particles();
  Estimate e = belief_.summary().estimate(p, config_.cluster_bin_size_xy, config_.cluster_bin_size_theta);
  const world::Pose2 since = odometry_.since_update();
  for (Cluster& c : e.clusters) c.mean = c.mean.compose(since);
  if (!e.clusters.empty()) e.pose = e.clusters.front().mean;
  return e;
}

}  // namespace localization
