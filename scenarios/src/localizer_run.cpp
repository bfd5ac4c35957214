#include "localizer_run.h"

#include <chrono>
#include <cmath>

#include "scenarios/confidence.h"
#include "sim/seeding.h"

namespace scenarios {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

LocalizerRun::LocalizerRun(const LocalizerSpec& spec, const Scenario& sc, std::size_t robot)
    : name_(spec.name),
      key_(sc.team() ? sc.robots.at(robot).id + "_" + spec.name : spec.name),
      robot_(robot),
      cameras_(spec.cameras) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string seed_name = "localizer:" + spec.name + (robot == 0 ? "" : ":" + sc.robots.at(robot).id);
  mcl_ = std::make_unique<localization::Mcl>(spec.config, sc.map, sim::derive_seed(sc.seed, seed_name));
  if (cameras_.positive) detection_model_.emplace(cameras_.model, *sc.map);
  const InitSpec& init = sc.robots.at(robot).init ? *sc.robots.at(robot).init : spec.init;
  if (init.mode == InitSpec::Mode::kGlobal) {
    mcl_->initialize_global();
  } else {
    const Eigen::Vector3d var = init.sigma.cwiseProduct(init.sigma);
    mcl_->initialize_gaussian(init.pose, var.asDiagonal());
  }
  construction_seconds_ = seconds_since(t0);
}

MetricsRow LocalizerRun::on_scan(const world::LaserScan& scan, double stamp, double rel,
                                 const std::optional<world::Pose2>& truth, const world::DistanceField& fit_field) {
  const auto t0 = std::chrono::steady_clock::now();
  const double setup_before = mcl_->setup_seconds();
  if (mcl_->on_laser(scan)) {
    // One-time work (the beam model's ray table) is setup, not update time.
    update_seconds_ += seconds_since(t0) - (mcl_->setup_seconds() - setup_before);
    ++updates_;
    // Particles after the update (it resamples first, and KLD may change the
    // count) times the beams the model weighed (invalid and max-range
    // readings cost nothing).
    particle_beams_ += static_cast<double>(mcl_->size()) * static_cast<double>(mcl_->last_beam_count());
  }
  last_estimate_ = mcl_->estimate();
  const localization::Estimate& est = last_estimate_;
  // At every scan, so the figure can be taken after convergence and over the
  // whole run; confident: position spread below kConvergedSpreadM (confidence.h).
  const double fit = beams_within_10cm(fit_field, scan, est.pose);
  const double position_sd = position_spread(est);
  fit_t_.push_back(rel);
  fit_.push_back(fit);
  confident_.push_back(position_sd < kConvergedSpreadM);
  path_.push_back(est.pose.translation());

  MetricsRow row;
  row.t = stamp;
  row.estimate = est.pose;
  if (truth) {
    row.truth = *truth;
    row.error_m = (est.pose.translation() - truth->translation()).norm();
    row.error_theta_deg = std::abs(world::angle_difference(est.pose.theta, truth->theta)) * 180.0 / M_PI;
    row.sample_error_m = mcl_->mean_sample_distance(truth->translation());
  } else {
    row.truth.x = row.truth.y = row.truth.theta = NAN;  // written as empty fields
    row.error_m = row.error_theta_deg = row.sample_error_m = NAN;
  }
  row.particles = mcl_->size();
  row.neff = mcl_->effective_sample_size();
  row.position_sd_m = position_sd;
  row.beams_within_10cm = fit;
  return row;
}

void LocalizerRun::on_detection(const world::Detection& d, bool learned, double rel) {
  if (!detection_model_) return;
  localization::DetectionObservation obs{d.stamp, d.camera_id, d.position, d.covariance};
  if (!learned) obs.covariance = cameras_.sigma_m * cameras_.sigma_m * Eigen::Matrix2d::Identity();
  const auto t0 = std::chrono::steady_clock::now();
  const bool applied = cameras_.resetting ? mcl_->apply_detection(*detection_model_, obs, *cameras_.resetting)
                                          : mcl_->apply_detection(*detection_model_, obs);
  camera_seconds_ += seconds_since(t0);
  if (!applied) return;  // older than the odometry kept
  ++detections_applied_;
  if (!first_detection_s_) first_detection_s_ = rel;
}

void LocalizerRun::on_empty_frames(const std::vector<const world::VisibilityRaster*>& rasters, double stamp) {
  if (!cameras_.negative || rasters.empty()) return;
  const auto t0 = std::chrono::steady_clock::now();
  if (mcl_->apply_negative_detections(rasters, stamp)) negative_frames_applied_ += rasters.size();
  camera_seconds_ += seconds_since(t0);
}

void LocalizerRun::on_robot_detection(const localization::RobotDetection& detection,
                                      const localization::DetectionObservation* reset_from,
                                      const std::optional<localization::DetectionResetting>& resetting) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool applied = reset_from && resetting ? mcl_->apply_robot_detection(detection, *reset_from, *resetting)
                                               : mcl_->weigh(detection).has_value();
  if (applied) ++robot_detections_applied_;
  camera_seconds_ += seconds_since(t0);
}

LocalizerProfile LocalizerRun::profile() const {
  return {key_, construction_seconds_ + mcl_->setup_seconds(), update_seconds_ + camera_seconds_};
}

SnapshotInput LocalizerRun::snapshot(const SnapshotScene& scene) const {
  SnapshotInput in;
  in.t = scene.t;
  in.title = scene.scenario->name + " / " + key_;
  in.map = scene.scenario->map.get();
  in.geometry = &scene.scenario->geometry;
  const auto& xs = mcl_->xs();
  const auto& ys = mcl_->ys();
  in.particles.reserve(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k) in.particles.emplace_back(xs[k], ys[k]);
  in.weights = mcl_->weights();
  in.has_truth = scene.truth.has_value();
  if (scene.truth) in.truth = *scene.truth;
  in.estimate = last_estimate_.pose;
  in.estimate_covariance = last_estimate_.covariance.topLeftCorner<2, 2>();
  in.scan = scene.scan;
  if (scene.true_path) in.true_path = *scene.true_path;
  in.estimated_path = path_;
  // What this localizer weighed: detections with the covariance it used,
  // and the views whose empty frames it counted against the particles there.
  in.detections = scene.detections;
  if (cameras_.positive)
    for (auto& d : in.detections)
      if (scene.learned_cameras.count(d.camera_id) == 0)
        d.covariance = cameras_.sigma_m * cameras_.sigma_m * Eigen::Matrix2d::Identity();
  in.cameras = scene.cameras;
  if (cameras_.negative)
    for (auto& v : in.cameras) v.negative = v.on && scene.empty_cameras.count(v.id) > 0;
  return in;
}

LocalizerSummary LocalizerRun::figures() const {
  LocalizerSummary f;
  if (updates_ > 0) f.ms_per_update = 1e3 * update_seconds_ / static_cast<double>(updates_);
  if (particle_beams_ > 0) f.ns_per_particle_beam = 1e9 * update_seconds_ / particle_beams_;
  const FitFigures fit = summarize_fit(fit_t_, fit_, confident_);
  f.beams_within_10cm = fit.after_convergence;
  f.beams_within_10cm_whole_run = fit.whole_run;
  f.confident_from_s = fit.confident_from_s;
  f.detections_applied = detections_applied_;
  f.negative_frames_applied = negative_frames_applied_;
  f.first_detection_s = first_detection_s_;
  f.detection_resets = mcl_->detection_reset_count();
  return f;
}

}  // namespace scenarios
