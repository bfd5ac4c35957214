#include "localization/mcl.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/kld.h"
#include "localization/motion/odometry_model.h"
#include "localization/resampling.h"
#include "localization/sensor/beam_model.h"
#include "localization/sensor/likelihood_field.h"
#include "localization/thread_pool.h"
#include "world/random.h"

namespace localization {

namespace {
constexpr double kMinusInf = -std::numeric_limits<double>::infinity();
}



Mcl::Mcl(MclConfig config, std::shared_ptr<const world::OccupancyGrid> map, std::uint64_t seed)
    : config_(std::move(config)), map_(std::move(map)), rng_(seed) {
  validate(config_);
  if (!map_) throw std::invalid_argument("Mcl: no map");
  for (std::size_t i = 0; i < map_->cells().size(); ++i)
    if (map_->cells()[i] == world::OccupancyGrid::kFree) free_cells_.push_back(i);
  if (free_cells_.empty()) throw std::invalid_argument("Mcl: the map has no free cell");
  if (config_.threads > 1) pool_ = std::make_unique<ThreadPool>(config_.threads);
  if (config_.laser_model == "beam")
    beam_ = std::make_unique<BeamModel>(config_.beam, map_, pool_.get());
  else
    likelihood_field_ = std::make_unique<LikelihoodFieldModel>(config_.likelihood_field, *map_);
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
  if (!update_pending_ && !enough) return false;
  if (weights_changed_) resample();
  heading_cache_valid_ = false;
  linear_weights_valid_ = false;
  if (have_odometry_) {
    OdometryMotionModel motion(config_.motion);
    motion.set_motion(OdometryMotionModel::decompose(odometry_at_update_, odometry_latest_));
    for (std::size_t i = 0; i < particles_.size(); ++i) motion.sample(particles_.x[i], particles_.y[i], particles_.theta[i], rng_);
    odometry_at_update_ = odometry_latest_;
  }
  sensor_update(scan);
  update_pending_ = false;
  ++updates_;
  return true;
}

void Mcl::sensor_update(const world::LaserScan& scan) {
  std::size_t beams = 0;
  log_likelihoods_.resize(particles_.size());
  double* out = log_likelihoods_.data();
  std::function<void(std::size_t, std::size_t)> chunk;
  if (beam_) {
    beam_->set_scan(scan);
    beams = beam_->beam_count();
    chunk = [&](std::size_t b, std::size_t e) { beam_->log_likelihoods(particles_, b, e, out + b); };
  } else {
    likelihood_field_->set_scan(scan);
    beams = likelihood_field_->beam_count();
    chunk = [&](std::size_t b, std::size_t e) { likelihood_field_->log_likelihoods(particles_, b, e, out + b); };
  }
  last_beam_count_ = beams;
  if (beams == 0) return;  // nothing to weigh by (every reading invalid or at max range)
  if (pool_)
    pool_->parallel_for(particles_.size(), chunk);
  else
    chunk(0, particles_.size());
  // The untempered marginal feeds the recovery averages; the tempered
  // likelihoods the weights.
  std::vector<double> joint(particles_.size());
  for (std::size_t i = 0; i < joint.size(); ++i) joint[i] = particles_.log_weight[i] + log_likelihoods_[i];
  const double log_marginal = log_sum_exp(joint);
  if (!std::isfinite(log_marginal)) {
    reweigh(log_likelihoods_);  // records the collapse
    return;
  }
  if (config_.laser_likelihood_exponent != 1.0)
    for (double& l : log_likelihoods_) l *= config_.laser_likelihood_exponent;
  last_tempering_ = 1.0;
  // Clustering costs more than the size check: only when tempering would act.
  const double fraction = config_.tempering_min_ess_fraction;
  if (fraction > 0.0 &&
      tempered_effective_sample_size(particles_.log_weight, log_likelihoods_, 1.0) < fraction * particles_.size() &&
      (!tracking_one_hypothesis() || injected_samples_win(joint)))
    last_tempering_ = tempering_factor(particles_.log_weight, log_likelihoods_, fraction);
  if (last_tempering_ < 1.0)
    for (double& l : log_likelihoods_) l *= last_tempering_;
  if (reweigh(log_likelihoods_) == kMinusInf) return;
  // Augmented MCL on the per-beam geometric mean of the marginal, so that a
  // scan with fewer valid beams does not look like a kidnapping.
  const double log_w_avg = log_marginal / static_cast<double>(beams);
  const RecoveryParams& r = config_.recovery;
  if (r.alpha_slow > 0.0 && r.alpha_fast > 0.0) {
    if (!recovery_started_) {
      log_w_slow_ = log_w_fast_ = log_w_avg;
      recovery_started_ = true;
    } else {
      log_w_slow_ = log_add_exp(std::log1p(-r.alpha_slow) + log_w_slow_, std::log(r.alpha_slow) + log_w_avg);
      log_w_fast_ = log_add_exp(std::log1p(-r.alpha_fast) + log_w_fast_, std::log(r.alpha_fast) + log_w_avg);
    }
  }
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
  ParticleSet hypotheses;
  hypotheses.resize(kept);
  for (std::size_t i = 0; i < kept; ++i) {
    hypotheses.x[i] = particles_.x[i];
    hypotheses.y[i] = particles_.y[i];
    hypotheses.theta[i] = particles_.theta[i];
    hypotheses.log_weight[i] = particles_.log_weight[i];
  }
  if (!std::isfinite(hypotheses.normalize())) return false;
  const Estimate e = estimate_from_particles(hypotheses, config_.cluster_bin_size_xy, config_.cluster_bin_size_theta);
  if (e.clusters.empty() || e.clusters.front().weight < kConvergedClusterWeight) return false;
  const Eigen::Matrix3d& c = e.clusters.front().covariance;
  return std::sqrt(std::max(0.0, c(0, 0) + c(1, 1))) < config_.tempering_min_spread;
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
  lw.swap(updated);
  particles_.normalize();
  weights_changed_ = true;
  linear_weights_valid_ = false;
  return log_marginal;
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
      !needs_resampling(particles_.effective_sample_size(), particles_.size(), config_.selective_resampling_fraction))
    return;
  const double offset = world::uniform01(rng_);
  const double rounding = world::uniform01(rng_);
  const std::vector<double> w = particles_.weights();
  auto random_count = [&](std::size_t n) {
    return std::min(n, static_cast<std::size_t>(std::floor(random_probability * static_cast<double>(n) + rounding)));
  };
  std::size_t count = config_.kld.enabled ? config_.min_particles : particles_.size();
  if (config_.kld.enabled) {
    // Grow the count until it covers the KLD bound of the bins its own draw
    // occupies (uniform samples each count as a new bin).
    BinCounter bins(config_.kld.bin_size_xy, config_.kld.bin_size_theta);
    for (;;) {
      const std::size_t randoms = random_count(count);
      bins.clear();
      for (std::size_t i : low_variance_indices(w, count - randoms, offset))
        bins.add(particles_.x[i], particles_.y[i], particles_.theta[i]);
      const double bound = kld_sample_bound(bins.count() + randoms, config_.kld.error, config_.kld.quantile);
      const std::size_t needed = static_cast<std::size_t>(std::min<double>(
          static_cast<double>(config_.max_particles), std::max<double>(static_cast<double>(config_.min_particles), std::ceil(bound))));
      if (needed <= count) break;
      count = needed;
    }
  }
  const std::size_t randoms = random_count(count);
  const std::vector<std::size_t> drawn = low_variance_indices(w, count - randoms, offset);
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

Estimate Mcl::estimate() const {
  Estimate e = estimate_from_particles(particles_, config_.cluster_bin_size_xy, config_.cluster_bin_size_theta);
  const world::Pose2 since = odometry_since_update();
  for (Cluster& c : e.clusters) c.mean = c.mean.compose(since);
  if (!e.clusters.empty()) e.pose = e.clusters.front().mean;
  return e;
}

double Mcl::mean_sample_distance(const Eigen::Vector2d& reference) const {
  const world::Pose2 since = odometry_since_update();
  double sum = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Eigen::Vector2d p = particles_.pose(i).transform_point(since.translation());
    sum += std::exp(particles_.log_weight[i]) * (p - reference).norm();
  }
  return sum;
}

}  // namespace localization
