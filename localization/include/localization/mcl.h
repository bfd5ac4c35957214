#pragma once
// Monte Carlo localization from laser and odometry (Probabilistic Robotics
// 8.3; the paper's Table 1), with KLD-sampling, augmented-MCL recovery and a
// generic weighting hook for other sensors (the camera detections).
//
// Order per filter update (on_laser, once the robot has moved enough):
// resample the weights of the previous update (and of any hook calls since),
// move every particle by the odometry since the last update, weigh by the
// scan. So the weights seen between updates carry all the evidence.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "localization/config.h"
#include "localization/estimate.h"
#include "localization/odometry_history.h"
#include "localization/particle_summary.h"
#include "localization/particles.h"
#include "localization/sensor/detection_model.h"
#include "localization/sensor/occluded_beams.h"
#include "localization/sensor/visibility_raster.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"
#include "world/random.h"

namespace world {
class DistanceField;
}

namespace localization {

class BeamModel;
class LikelihoodFieldModel;
class ThreadPool;

class Mcl {
 public:
  // Throws std::invalid_argument for an invalid config or a map without free cells.
  Mcl(MclConfig config, std::shared_ptr<const world::OccupancyGrid> map, std::uint64_t seed);
  ~Mcl();
  Mcl(Mcl&&) noexcept;
  Mcl& operator=(Mcl&&) noexcept;

  // max_particles poses uniform over the map's free cells, uniform headings.
  void initialize_global();
  // max_particles poses from a Gaussian (x, y, theta; m^2, rad^2) around `mean`.
  void initialize_gaussian(const world::Pose2& mean, const Eigen::Matrix3d& covariance);

  // Keeps the latest odometry; the motion is applied at the next update.
  void on_odometry(const world::OdometryReading& odom);
  // Runs a filter update when this is the first scan since initialization or
  // the odometry moved by update_min_d or turned by update_min_a; returns
  // whether it did. Initializes globally first if never initialized.
  bool on_laser(const world::LaserScan& scan);
  // Multiplies every weight by exp(log_likelihood(pose)), then normalises;
  // `pose` is the particle moved by the odometry since the last update (the
  // robot's pose now, as for estimate()).
  // A result of -inf or NaN for every particle is a collapse: the call is
  // ignored and the next resampling draws uniform samples instead.
  void apply_log_likelihood(const std::function<double(const world::Pose2&)>& log_likelihood);

  // Camera observations (issue 13), applied when they arrive. `stamp` is the
  // capture time: each particle is weighed at its pose then, i.e. moved back
  // by the odometry between `stamp` and the latest reading (interpolated
  // between the two readings around it). Each returns false and changes
  // nothing when `stamp` is older than the odometry kept
  // (kOdometryHistorySeconds); without any odometry, poses are taken as now.
  // A collapse is handled as by apply_log_likelihood.
  static constexpr double kOdometryHistorySeconds = 5.0;
  bool apply_log_likelihood_at(double stamp, const std::function<double(const world::Pose2&)>& log_likelihood);
  // A camera saw the robot: weights times the detection model (eq. 7/8).
  // Throws std::invalid_argument (the model's) for an invalid covariance,
  // before anything changes.
  bool apply_detection(const DetectionModel& model, const DetectionObservation& detection);
  // The same, then sensor resetting when the belief cannot explain the
  // detection (DetectionResetting); the drawn poses are the robot's at the
  // capture stamp, moved to now by the odometry since, like every particle.
  // Throws std::invalid_argument for `below` outside (0, 1] or `share` outside (0, 1).
  bool apply_detection(const DetectionModel& model, const DetectionObservation& detection,
                       const DetectionResetting& resetting);
  // A camera that is on processed a frame captured at `stamp` and did not
  // find the robot: weights times the raster's factor, one lookup per particle.
  bool apply_negative_detection(const VisibilityRaster& raster, double stamp);
  // Several cameras' frames captured at `stamp`, none with the robot: the
  // product of their factors, in one pass over the particles (cheaper per
  // camera than one call each; the same weights up to rounding).
  bool apply_negative_detections(const std::vector<const VisibilityRaster*>& rasters, double stamp);
  // The odometry pose at `stamp` as the camera updates use it (nothing when
  // no odometry was received or `stamp` is older than the history).
  std::optional<world::Pose2> odometry_at(double stamp) const { return odometry_history_.at(stamp); }
  std::size_t detection_count() const { return detections_; }
  std::size_t negative_detection_count() const { return negative_detections_; }
  // Detections that reset part of the belief (apply_detection with resetting).
  std::size_t detection_reset_count() const { return detection_resets_; }

  // The heaviest cluster's mean and covariance, and all clusters. Poses are
  // moved by the odometry received since the last update, so the estimate
  // follows the robot between updates.
  Estimate estimate() const;
  std::size_t size() const { return particles_.size(); }
  double effective_sample_size() const { return summary_.effective_sample_size(particles_); }
  // Particles as of the last update (not moved by later odometry).
  const std::vector<double>& xs() const { return particles_.x; }
  const std::vector<double>& ys() const { return particles_.y; }
  const std::vector<double>& thetas() const { return particles_.theta; }
  std::vector<double> weights() const { return particles_.weights(); }
  const ParticleSet& particles() const { return particles_; }
  // The paper's error: sum of w_i * |p_i - reference| (metres) over all
  // particles, each moved by the odometry since the last update.
  double mean_sample_distance(const Eigen::Vector2d& reference) const;

  const MclConfig& config() const { return config_; }
  std::size_t update_count() const { return updates_; }
  std::size_t collapse_count() const { return collapses_; }
  // Probability that the next resampling replaces a sample by a uniform one.
  double random_sample_probability() const;
  // The factor the last scan's log-likelihoods were scaled by (1: none).
  double last_tempering() const { return last_tempering_; }
  // Beams the last update weighed each particle by (valid ones of those
  // selected; max-range readings count for the beam model only).
  std::size_t last_beam_count() const { return last_beam_count_; }
  // Updates whose motion came from the laser's own hypothesis instead of the
  // odometry (config odometry_check), and updates that searched for one.
  std::size_t odometry_rejection_count() const { return odometry_rejections_; }
  std::size_t odometry_check_count() const { return odometry_checks_; }
  // Wall seconds of one-time work inside the updates so far (the beam
  // model's ray table, built at the first scan): setup, not update time.
  double setup_seconds() const;
  // Beams of the last update that augmented MCL left out as occluded
  // (RecoveryParams::occlusion_margin), and updates that left any out.
  std::size_t last_occluded_beam_count() const { return last_occluded_beams_; }
  std::size_t occluded_update_count() const { return occluded_updates_; }
  // Updates weighed by the likelihood field's tracking field (LikelihoodFieldParams::tracking_hit_stddev).
  std::size_t tracking_field_update_count() const { return tracking_field_updates_; }
  bool last_update_used_tracking_field() const { return tracking_field_weighs_; }

 private:
  // Uniform weights and a clean filter state after the particles were (re)drawn.
  void start_from_new_particles();
  // `check`: the odometry check may replace the motion just applied;
  // `reversed`: the odometry went back on itself since the last update.
  void sensor_update(const world::LaserScan& scan, bool check, bool reversed);
  // The scan's log-likelihood of each of `set`'s poses (set_scan done).
  void scan_log_likelihoods(const ParticleSet& set, std::vector<double>& out);
  // With a tracking field: weighs the particles by both fields in one pass,
  // picks the one this update weighs by (the tracking one while one compact
  // hypothesis is tracked, no recovery is under way and its weights keep
  // enough samples effective) into log_likelihoods_ and the model, and
  // carries log_w_recent_ to its scale when it changes.
  void choose_field(std::size_t beams);
  // What augmented MCL averages: unoccluded_log_per_beam by the default
  // field, whichever weighs (`default_values_current`: other_field_log_likelihoods_
  // holds the default field's values of particles_).
  double alarm_log_per_beam(const world::LaserScan& scan, const std::vector<double>& joint, double log_marginal,
                            std::size_t beams, bool default_values_current);
  // The odometry check (OdometryCheckParams): when the scan does not support
  // the reported motion (or the odometry reversed), moves before_motion_ by the laser's own motion
  // instead; when that explains the scan, it replaces particles_,
  // log_likelihoods_, `joint` and `log_marginal`. Returns whether it did.
  bool check_odometry(const world::LaserScan& scan, bool reversed, std::size_t beams, std::vector<double>& joint,
                      double& log_marginal);
  // The pose near `centre` (within radius_xy metres, radius_theta radians)
  // whose scan log-likelihood is largest: a coarse grid, refined twice.
  world::Pose2 match_scan(const world::Pose2& centre, double radius_xy, double radius_theta);
  // The per-beam log marginal that augmented MCL averages: of the beams
  // that are not short at the mean of the tracked hypothesis
  // (occlusion_margin), or of all `beams` when there is none (joint: the
  // samples' log-weights plus this scan's untempered log-likelihoods,
  // log_marginal its log_sum_exp). Keeps those short beams for the
  // odometry check's comparison.
  double unoccluded_log_per_beam(const world::LaserScan& scan, const std::vector<double>& joint, double log_marginal,
                                 std::size_t beams);
  // log_sum_exp of `set_joint` less the log-likelihoods of `occluded`'s
  // beams (a copy of `scan` with only those; the model is given `scan` back).
  double unoccluded_log_marginal(const world::LaserScan& scan, const world::LaserScan& occluded, const ParticleSet& set,
                                 const std::vector<double>& set_joint);
  // Adds per-particle log-likelihoods; returns the log of the average
  // likelihood (the marginal), -inf on collapse (weights untouched).
  double reweigh(const std::vector<double>& log_likelihoods);
  // Makes `updated` (swapped out) the log-weights, normalised by its log_total.
  void take_log_weights(std::vector<double>& updated, double log_total);
  // The heaviest cluster holds >= 90% of the weight and is compact
  // (tempering_min_spread), not counting injected uniform samples: no
  // tempering then.
  bool tracking_one_hypothesis() const;
  // The injected uniform samples would take most of the weight (joint: old
  // log-weights plus this scan's log-likelihoods): tempering then too.
  bool injected_samples_win(const std::vector<double>& joint) const;
  void resample();
  void uniform_pose(double& x, double& y, double& theta);
  world::Pose2 odometry_since_update() const;
  // The motion from the last update's odometry to the odometry at `stamp`
  // (what moves a particle to its pose at `stamp`); nothing when too old.
  std::optional<world::Pose2> odometry_from_update_to(double stamp) const;
  // cos and sin of every particle's heading, recomputed after the particles moved.
  void update_heading_cache();
  // compact_mean of particles_' tracked samples (not the injected ones),
  // computed once per update: choose_field and the occlusion rule ask for
  // it on the same particles and weights. Forgotten when they change.
  const std::optional<world::Pose2>& tracked_mean();

  MclConfig config_;
  std::shared_ptr<const world::OccupancyGrid> map_;
  world::Mt19937_64 rng_;  // std::mt19937_64's numbers, faster (world/random.h)
  ParticleSet particles_;
  std::vector<double> log_likelihoods_;  // scratch, one per particle
  // With a tracking field, the same particles by the field that does not
  // weigh (choose_field); after an update weighed by the tracking field,
  // the default field's values of the particles before any odometry check.
  std::vector<double> other_field_log_likelihoods_;
  // Whether log_w_recent_ is of the tracking field's marginals; the moving
  // average (kRecentRate) of the tracking field's effective sample size
  // fraction over the updates that could use it.
  bool recent_on_tracking_field_ = false;
  bool tracking_field_weighs_ = false;  // in the update under way, or the last one
  bool precise_track_ = false;          // the same update's (choose_field): the occlusion rule applies
  std::optional<world::Pose2> tracked_mean_;  // tracked_mean()'s, while tracked_mean_valid_
  bool tracked_mean_valid_ = false;
  double tracking_ess_average_ = 0.0;
  bool tracking_ess_valid_ = false;
  // The tracking field's joint (old log-weights plus its log-likelihoods),
  // its log_sum_exp and effective sample size, as choose_field sized it:
  // when that field then weighs, the update's own sums are these.
  struct JointSums {
    std::vector<double> joint;
    double log_total = 0.0;
    double ess = 0.0;
    bool valid = false;
  } tracking_sums_;
  std::size_t tracking_field_updates_ = 0;
  std::vector<std::size_t> free_cells_;  // row-major indices of the map's free cells
  std::unique_ptr<ThreadPool> pool_;
  std::unique_ptr<LikelihoodFieldModel> likelihood_field_;
  std::unique_ptr<BeamModel> beam_;

  bool initialized_ = false;
  bool update_pending_ = true;   // the next scan updates regardless of motion
  bool weights_changed_ = false; // evidence since the last resampling
  bool have_odometry_ = false;
  world::Pose2 odometry_latest_, odometry_at_update_;
  OdometryHistory odometry_history_{kOdometryHistorySeconds};
  // Headings' cos and sin for the camera updates: a sincos per particle costs
  // more than the whole negative update (see localization_bench).
  // Floats: half the memory traffic, and 6e-8 relative error on a few
  // centimetres of offset is nothing.
  std::vector<float> cos_theta_, sin_theta_;
  bool heading_cache_valid_ = false;
  // exp(log_weight), kept by the negative update so that it normalises
  // without an exp per particle (2000 particles: 36 ns per particle through
  // reweigh, 3 with this; localization_bench); invalid after any other weight change.
  std::vector<double> linear_weights_;
  bool linear_weights_valid_ = false;
  std::size_t detections_ = 0, negative_detections_ = 0, detection_resets_ = 0;
  // Weighs by one detection; returns P(inlier | belief) (0 on a collapse), or
  // nothing when `stamp` is older than the odometry kept.
  std::optional<double> weigh_detection(const DetectionLikelihood& likelihood, double stamp);
  // Replaces the lightest particles by draws from the detection (DetectionResetting).
  void reset_from_detection(const DetectionObservation& detection, double share, const world::Pose2& offset);
  // Augmented MCL state: logs of the slow and fast averages of the per-beam likelihood.
  double log_w_slow_ = 0.0, log_w_fast_ = 0.0;
  bool recovery_started_ = false;
  bool collapsed_ = false;
  // The last resampling's uniform samples, at the end of the particle arrays.
  std::size_t injected_ = 0;
  std::size_t updates_ = 0, collapses_ = 0;
  // The odometry check: the particles before the last motion, its own
  // engine (a check that changes nothing leaves the filter's draws as they
  // were), the recent per-beam log marginal (moving average, rate 0.1).
  ParticleSet before_motion_;
  world::Mt19937_64 check_rng_;
  double log_w_recent_ = 0.0;
  // The odometry's path since the last update: summed increment lengths
  // (metres) and turns (radians), the odometry check's search window.
  double odometry_path_xy_ = 0.0, odometry_path_theta_ = 0.0;
  bool recent_valid_ = false;
  std::size_t odometry_rejections_ = 0, odometry_checks_ = 0;
  double last_tempering_ = 1.0;
  std::size_t last_beam_count_ = 0;
  // estimate() and mean_sample_distance() between updates, when the
  // particles are as they were (a run asks for both at every scan).
  mutable ParticleSummary summary_;
  // Ray casts for the occluded beams: the map's clearance (world::cast_ray).
  std::unique_ptr<world::RayCaster> clearance_caster_;  // the map and its clearance, for classify_beams
  std::size_t last_occluded_beams_ = 0, occluded_updates_ = 0;
  std::vector<ClassifiedBeam> occluded_classes_;  // the last scan's beams at the tracked mean
};

}  // namespace localization
