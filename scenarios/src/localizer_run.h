#pragma once
// One localizer of a run (private to the runner): its filter, the path and
// the cost and fit figures the run keeps for it, its metrics row at each
// scan and its belief snapshot. The run loop only dispatches measurements:
// "next measurement -> every localizer".

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "localization/mcl.h"
#include "localization/sensor/robot_detection.h"
#include "scenarios/metrics.h"
#include "scenarios/run_profile.h"
#include "scenarios/scenario.h"
#include "scenarios/snapshot.h"
#include "world/distance_field.h"

namespace scenarios {

// What a snapshot shows besides the localizer: the same for every localizer.
struct SnapshotScene {
  double t = 0.0;  // seconds from the start
  const Scenario* scenario = nullptr;
  const world::LaserScan* scan = nullptr;
  std::optional<world::Pose2> truth;
  const std::vector<Eigen::Vector2d>* true_path = nullptr;
  std::vector<world::Detection> detections;  // recent ones
  std::vector<CameraView> cameras;
  std::set<std::string> learned_cameras;  // their detections carry a learned covariance
  std::set<std::string> empty_cameras;    // their latest frame showed no robot
};

class LocalizerRun {
 public:
  // Robot `robot`'s localizer of `spec`: seeded derive_seed(scenario seed,
  // "localizer:" + name) (for a robot other than the team's first, with ":" +
  // its id appended), initialized as the robot's init says, else as the spec's.
  LocalizerRun(const LocalizerSpec& spec, const Scenario& scenario, std::size_t robot = 0);

  const std::string& name() const { return name_; }
  // What names its files and summary entry: the name, and in a team
  // "<robot>_<name>" (trajectory_<robot>_<localizer>.tum).
  const std::string& key() const { return key_; }
  std::size_t robot() const { return robot_; }
  const localization::Mcl& filter() const { return *mcl_; }
  // Whether it weighs positive camera detections.
  bool weighs_detections() const { return cameras_.positive; }

  void on_odometry(const world::OdometryReading& odometry) { mcl_->on_odometry(odometry); }
  // The filter update for a scan (timed when it ran), then the scan's metrics
  // row at stamp `stamp` (`rel` seconds from the start); truth may be absent (a log).
  MetricsRow on_scan(const world::LaserScan& scan, double stamp, double rel, const std::optional<world::Pose2>& truth,
                     const world::DistanceField& fit_field);

  // A camera saw the robot: weighed by the detection model when this
  // localizer uses positive detections. `learned` says the detection's
  // covariance comes from a learned model; otherwise the spec's sigma is used.
  void on_detection(const world::Detection& detection, bool learned, double rel);
  // Cameras that are on processed frames captured at `stamp` without finding
  // the robot: weighed by their rasters when this localizer uses negative
  // ones, in one pass over the particles (Mcl::apply_negative_detections).
  void on_empty_frames(const std::vector<const world::VisibilityRaster*>& rasters, double stamp);
  // Another robot's belief through a sighting between the two (TeamInput
  // decides when), with sensor resetting from `reset_from` when given and
  // `resetting` is on; counted when the filter took it.
  void on_robot_detection(const localization::RobotDetection& detection,
                          const localization::DetectionObservation* reset_from,
                          const std::optional<localization::DetectionResetting>& resetting);
  std::size_t robot_detections_applied() const { return robot_detections_applied_; }

  SnapshotInput snapshot(const SnapshotScene& scene) const;
  // Cost per update and the reference-free fit figures (LocalizerSummary's runner fields).
  LocalizerSummary figures() const;
  // Its wall time: setup (construction, one-time work in the updates) and updates.
  LocalizerProfile profile() const;
  // The part of the setup done inside the updates (Mcl::setup_seconds).
  double setup_seconds_in_updates() const { return mcl_->setup_seconds(); }

 private:
  std::string name_, key_;
  std::size_t robot_ = 0;
  CameraDetectionSpec cameras_;
  std::unique_ptr<localization::Mcl> mcl_;
  std::optional<localization::DetectionModel> detection_model_;  // when it uses positive detections
  std::size_t detections_applied_ = 0, negative_frames_applied_ = 0, robot_detections_applied_ = 0;
  std::optional<double> first_detection_s_;
  localization::Estimate last_estimate_;
  std::vector<Eigen::Vector2d> path_;
  double update_seconds_ = 0.0;  // laser updates, one-time work left out
  double camera_seconds_ = 0.0;  // camera updates
  double construction_seconds_ = 0.0;
  std::size_t updates_ = 0;
  double particle_beams_ = 0.0;
  // Per scan: time from the start, beams within 10 cm at the estimate, confident.
  std::vector<double> fit_t_, fit_;
  std::vector<bool> confident_;
};

}  // namespace scenarios
