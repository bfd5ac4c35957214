#pragma once
// Monte Carlo localization from laser and odometry (Probabilistic Robotics
// 8.3; the paper's Table 1), made of parts with one job each:
//
//   belief       Belief: the particles and what is derived from them
//   motion       OdometryTrack (the odometry since the last update) and
//                OdometryMotionModel (sample_motion_model_odometry)
//   laser        LaserModel: the likelihood field or the beam model, with
//                TrackingFieldChoice (which field weighs), OcclusionRule,
//                OdometryCheck (the laser's own motion) and Tempering
//   measurements MeasurementModels: camera detection, camera
//                non-detection, a pose log-likelihood (weigh(m) below)
//   policies     SampleSize (KLD), AugmentedMcl (recovery), Resampler,
//                SensorResetting
//   estimator    the belief's ParticleSummary: clusters, estimate, error
//
// A filter update (on_laser, once the robot has moved enough): resample the
// weights of the previous update (and of any weighing since), move every
// particle by the odometry since the last update, weigh by the scan. So the
// weights seen between updates carry all the evidence.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <vector>

#include "localization/belief.h"
#include "localization/config.h"
#include "localization/estimate.h"
#include "localization/free_space.h"
#include "localization/motion/odometry_track.h"
#include "localization/policies/augmented_mcl.h"
#include "localization/policies/occlusion.h"
#include "localization/policies/odometry_check.h"
#include "localization/policies/resampler.h"
#include "localization/policies/sensor_resetting.h"
#include "localization/policies/tempering.h"
#include "localization/policies/tracking_field.h"
#include "localization/sensor/laser_model.h"
#include "localization/sensor/measurement_models.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"
#include "world/random.h"

namespace localization {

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
  void on_odometry(const world::OdometryReading& odom) { odometry_.add(odom); }
  // Runs a filter update when this is the first scan since initialization or
  // the odometry moved by update_min_d or turned by update_min_a; returns
  // whether it did. Initializes globally first if never initialized.
  bool on_laser(const world::LaserScan& scan);

  // Weighs the belief by `measurement` with the model MeasurementModels
  // lists for its type, each particle at its pose at the measurement's
  // capture stamp: moved back by the odometry between the stamp and the
  // latest reading (interpolated between the two readings around it).
  // Nothing, and nothing changes, when the stamp is older than the odometry
  // kept (kOdometryHistorySeconds); without any odometry, poses are taken
  // as now. Initializes globally first if never initialized.
  static constexpr double kOdometryHistorySeconds = 5.0;
  template <class Measurement>
  auto weigh(const Measurement& measurement) {
    using Model = ModelOf_t<Measurement>;
    static_assert(!std::is_void_v<Model>, "no model in MeasurementModels weighs this measurement");
    using Result = decltype(std::declval<Model&>().weigh(belief_, world::Pose2(), measurement));
    if (belief_.size() == 0) initialize_global();
    const std::optional<world::Pose2> motion = motion_to(measurement.stamp);
    if (!motion) return std::optional<Result>();
    return std::optional<Result>(std::get<Model>(models_).weigh(belief_, *motion, measurement));
  }

  // The same for the models, as the callers name them. A result of -inf or
  // NaN for every particle is a collapse: ignored, and the next resampling
  // draws uniform samples instead.
  // Each particle as moved by the odometry since the last update (the robot's pose now, as for estimate()).
  void apply_log_likelihood(const std::function<double(const world::Pose2&)>& log_likelihood) {
    weigh(PoseLogLikelihood{std::nullopt, log_likelihood});
  }
  bool apply_log_likelihood_at(double stamp, const std::function<double(const world::Pose2&)>& log_likelihood) {
    return weigh(PoseLogLikelihood{stamp, log_likelihood}).has_value();
  }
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
  // Another robot of the team saw this one, or this one it: weights times
  // its belief through the sighting (RobotDetectionModel, eq. 8), then
  // sensor resetting from `reset_from` (where the other robot's estimate and
  // the sighting put this one) when the belief cannot explain the sighting,
  // as for a camera's detection. Throws as apply_detection does.
  bool apply_robot_detection(const RobotDetection& detection, const DetectionObservation& reset_from,
                             const DetectionResetting& resetting);
  // A camera that is on processed a frame captured at `stamp` and did not
  // find the robot: weights times the raster's factor, one lookup per particle.
  bool apply_negative_detection(const world::VisibilityRaster& raster, double stamp) {
    return apply_negative_detections({&raster}, stamp);
  }
  // Several cameras' frames captured at `stamp`, none with the robot: the
  // product of their factors, in one pass over the particles (cheaper per
  // camera than one call each; the same weights up to rounding).
  bool apply_negative_detections(const std::vector<const world::VisibilityRaster*>& rasters, double stamp) {
    return weigh(CameraNonDetection{stamp, rasters}).has_value();
  }
  // The odometry from the last update to `stamp`: what moves particles() to
  // the robot's poses then, as weigh() moves them (for another robot's
  // TeamDensity of this one's belief); nothing when `stamp` is older than
  // the history.
  std::optional<world::Pose2> motion_since_update(double stamp) const { return motion_to(stamp); }
  // The odometry pose at `stamp` as the camera updates use it (nothing when
  // no odometry was received or `stamp` is older than the history).
  std::optional<world::Pose2> odometry_at(double stamp) const { return odometry_.at(stamp); }
  std::size_t detection_count() const { return std::get<CameraDetectionModel>(models_).count(); }
  std::size_t negative_detection_count() const { return std::get<CameraNonDetectionModel>(models_).count(); }
  // Detections that reset part of the belief (apply_detection with resetting).
  std::size_t detection_reset_count() const { return resetting_.count(); }

  // The heaviest cluster's mean and covariance, and all clusters. Poses are
  // moved by the odometry received since the last update, so the estimate
  // follows the robot between updates.
  Estimate estimate() const;
  std::size_t size() const { return belief_.size(); }
  double effective_sample_size() const { return belief_.summary().effective_sample_size(belief_.particles()); }
  // Particles as of the last update (not moved by later odometry).
  const std::vector<double>& xs() const { return belief_.particles().x; }
  const std::vector<double>& ys() const { return belief_.particles().y; }
  const std::vector<double>& thetas() const { return belief_.particles().theta; }
  std::vector<double> weights() const { return belief_.particles().weights(); }
  const ParticleSet& particles() const { return belief_.particles(); }
  // The paper's error: sum of w_i * |p_i - reference| (metres) over all
  // particles, each moved by the odometry since the last update.
  double mean_sample_distance(const Eigen::Vector2d& reference) const {
    return belief_.summary().mean_sample_distance(belief_.particles(), odometry_.since_update(), reference);
  }

  const MclConfig& config() const { return config_; }
  std::size_t update_count() const { return updates_; }
  std::size_t collapse_count() const { return belief_.collapse_count(); }
  // Probability that the next resampling replaces a sample by a uniform one.
  double random_sample_probability() const { return recovery_.random_sample_probability(belief_.collapsed()); }
  // The factor the last scan's log-likelihoods were scaled by (1: none).
  double last_tempering() const { return last_tempering_; }
  // Beams the last update weighed each particle by (valid ones of those
  // selected; max-range readings count for the beam model only).
  std::size_t last_beam_count() const { return last_beam_count_; }
  // Updates whose motion came from the laser's own hypothesis instead of the
  // odometry (config odometry_check), and updates that searched for one.
  std::size_t odometry_rejection_count() const { return odometry_check_.rejection_count(); }
  std::size_t odometry_check_count() const { return odometry_check_.check_count(); }
  // Wall seconds of one-time work inside the updates so far (the beam
  // model's ray table, built at the first scan): setup, not update time.
  double setup_seconds() const { return laser_->setup_seconds(); }
  // Beams of the last update that augmented MCL left out as occluded
  // (RecoveryParams::occlusion_margin), and updates that left any out.
  std::size_t last_occluded_beam_count() const { return occlusion_ ? occlusion_->last_short_count() : 0; }
  std::size_t occluded_update_count() const { return occluded_updates_; }
  // Updates weighed by the likelihood field's tracking field (LikelihoodFieldParams::tracking_hit_stddev).
  std::size_t tracking_field_update_count() const { return tracking_field_ ? tracking_field_->update_count() : 0; }
  bool last_update_used_tracking_field() const { return last_field_ == Field::kTracking; }

 private:
  // Every part's state for new particles.
  void start(ParticleSet poses);
  // The motion from the last update to the odometry at `stamp` (nothing
  // when too old); since the last update for no stamp.
  std::optional<world::Pose2> motion_to(double stamp) const { return odometry_.from_update_to(stamp); }
  std::optional<world::Pose2> motion_to(const std::optional<double>& stamp) const {
    return stamp ? motion_to(*stamp) : std::optional<world::Pose2>(odometry_.since_update());
  }
  // Weighs the moved particles by the scan; `check`: the odometry's motion
  // when the odometry check may replace it; `reversed`: the odometry went
  // back on itself since the last update.
  void sensor_update(const world::LaserScan& scan, const std::optional<OdometryTrack::Motion>& check, bool reversed);
  // What augmented MCL averages: the occlusion rule's per-beam marginal by
  // the default field, whichever weighs, around `tracked` (`default_values`:
  // that field's values of the particles, or none to compute them).
  double alarm_log_per_beam(const world::LaserScan& scan, const LaserReading& reading, const FieldChoice& choice,
                            const std::vector<double>& joint, double log_marginal,
                            const std::optional<world::Pose2>& tracked, const std::vector<double>* default_values);
  // The compact mean of the tracked samples (compact_mean), as the field
  // choice and the occlusion rule read it.
  std::optional<world::Pose2> tracked_mean() const;

  MclConfig config_;
  FreeSpace free_space_;   // where uniform samples go
  world::Mt19937_64 rng_;  // the filter's draws (std::mt19937_64's numbers, faster: world/random.h)
  std::unique_ptr<ThreadPool> pool_;  // the laser models' threads (threads > 1)
  // Belief and estimator.
  Belief belief_;
  // Motion (OdometryMotionModel is built for each update from config_.motion).
  OdometryTrack odometry_{kOdometryHistorySeconds};
  // The laser update.
  std::unique_ptr<LaserModel> laser_;
  std::optional<TrackingFieldChoice> tracking_field_;  // with a tracking field
  std::optional<OcclusionRule> occlusion_;              // with the likelihood field and a margin
  OdometryCheck odometry_check_;
  Tempering tempering_;
  // The other measurements.
  MeasurementModels models_;
  // Recovery, sample size and resampling.
  AugmentedMcl recovery_;
  Resampler resampler_;
  SensorResetting resetting_;

  bool update_pending_ = true;  // the next scan updates regardless of motion
  std::size_t updates_ = 0, occluded_updates_ = 0;
  // The last update's figures.
  std::size_t last_beam_count_ = 0;
  double last_tempering_ = 1.0;
  Field last_field_ = Field::kDefault;
  // Per-particle scratch of the laser update: by the weighing field, and by the other one.
  std::vector<double> log_likelihoods_, other_log_likelihoods_;
};

}  // namespace localization
