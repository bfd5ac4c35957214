#pragma once
// A scenario file: everything one run needs. The loader validates the whole
// file before anything is run or written (unknown keys, wrong types, values
// out of range, missing files, a start pose inside a wall) and throws
// world::InputError naming file, line and key. Keys: scenarios/README.md.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cameras/calibration_file.h"
#include "localization/mcl.h"
#include "localization/policies/team_exchange.h"
#include "localization/sensor/team_density.h"
#include "scenarios/log_source.h"
#include "cameras/camera_config.h"
#include "sim/config.h"
#include "world/geometry.h"
#include "world/occupancy_grid.h"

namespace world {
class YamlNode;
}

namespace scenarios {

struct InitSpec {
  // kFirstReference (a log source only): the log's first reference pose, as
  // kPose once the log is opened (open_log).
  enum class Mode { kGlobal, kPose, kFirstReference };
  Mode mode = Mode::kGlobal;
  world::Pose2 pose;                                 // kPose: mean
  Eigen::Vector3d sigma{0.1, 0.1, 0.05};             // kPose: std dev of x, y (m) and theta (rad)
};

// Which camera observations a localizer weighs (its `camera_detections` key).
struct CameraDetectionSpec {
  bool positive = false;  // a camera saw the robot: the detection model (eq. 7/8)
  bool negative = false;  // a camera processed a frame and did not: its visibility raster
  // Metres: the detection's standard deviation for a camera without a learned
  // model (`calibration: truth`); the paper's learned figure. Never the
  // simulator's own pixel noise, or the filter would be judged by its noise generator.
  double sigma_m = 0.15;
  localization::DetectionModelParams model;  // the outlier floor
  // Sensor resetting from a detection the belief cannot explain (global
  // localization, kidnapping); nothing: never (`reset_share: 0`).
  std::optional<localization::DetectionResetting> resetting = localization::DetectionResetting{};
  // Metres: a belief whose position spread is wider tells the other robot
  // too little to pay for its density (a globally lost one), and is not
  // used (`informative_below`).
  double informative_below_m = 1.0;
};

// Whether a localizer weighs what the team's robot-mounted cameras saw of
// other robots (its `robot_detections` key; eq. 8 with the other robot's
// belief, localization/sensor/team_density.h).
struct RobotDetectionSpec {
  bool positive = false;  // use: positive
  localization::TeamDensityParams density;  // outlier_weight (eps)
  localization::TeamExchangeParams gate;    // min_travel, min_turn: information is not counted twice
  // The detected robot's sensor resetting from a sighting its belief cannot
  // explain (reset_share, reset_below; reset_share: 0 turns it off).
  std::optional<localization::DetectionResetting> resetting = localization::DetectionResetting{};
  // Metres: a belief whose position spread is wider tells the other robot
  // too little to pay for its density (a globally lost one), and is not
  // used (`informative_below`).
  double informative_below_m = 1.0;
};

struct LocalizerSpec {
  std::string name;  // unique, [A-Za-z0-9_+-]+ (it names files)
  localization::MclConfig config;
  InitSpec init;
  CameraDetectionSpec cameras;
  RobotDetectionSpec robots;
};

// A robot of the team as the localizers see it (one per sim.robots entry, in
// its order; a log's and a lone robot's: one, id "robot").
struct RobotSpec {
  std::string id = "robot";
  // Its `robots:` entry's `init`: replaces every localizer's own for this
  // robot (one robot of a team knows where it starts, another does not).
  std::optional<InitSpec> init;
  std::vector<cameras::CameraConfig> cameras;  // mounted on it (CameraConfig::mounted_on), its entry's `cameras:`
};

struct OutputSpec {
  double snapshot_interval_s = 0.0;   // 0: none at an interval
  std::vector<double> snapshot_times; // seconds, besides the interval
  bool frames = false;                // write camera frames
  double pixels_per_metre = 40.0;     // snapshot scale
};

struct Scenario {
  std::string file;
  std::string name;
  std::uint64_t seed = 0;
  double duration_s = 0.0;  // a log's: its span, once opened (open_log)
  // Where the stream comes from: the simulator (the world, robot and camera
  // keys below), or with `source:` a recorded log in its place (the keys of
  // the simulator absent; map from the source, geometry empty).
  std::optional<LogSourceSpec> log;
  world::WorldGeometry geometry;
  std::shared_ptr<const world::OccupancyGrid> map;
  sim::SimulatorConfig sim;
  std::vector<cameras::CameraConfig> cameras;  // fixed environmental cameras (may be empty)
  // Cameras whose `calibration` names a file: id -> what the file says.
  // Cameras not listed back-project through the simulator's true camera.
  std::map<std::string, cameras::CameraCalibration> calibrations;
  std::vector<LocalizerSpec> localizers;  // each robot runs every one of them
  std::vector<RobotSpec> robots{RobotSpec{}};
  OutputSpec outputs;

  bool team() const { return robots.size() > 1; }
};

struct LoadOptions {
  std::vector<std::string> overrides;  // "key.path=value"
  std::optional<std::uint64_t> seed;   // replaces the file's seed
  // A calibration file for every camera (`dsmcl run --calibration`): it must
  // name exactly the scenario's cameras.
  std::string calibration_file;
};

Scenario load_scenario(const std::string& path, const LoadOptions& options = {});

// A scenario over a recorded log, from its parts (`dsmcl replay`'s flags;
// a file's `source:` section is read into the same): `localizer` one
// localizers entry (default name "mcl"), validated by the same parsers.
struct LogRunRequest {
  std::string name;
  std::uint64_t seed = 1;
  LogSourceSpec source;
  const world::YamlNode* localizer = nullptr;
  std::optional<InitSpec> init;  // replaces the localizer's own init
  double snapshot_interval_s = 0.0;
};
Scenario log_scenario(const LogRunRequest& request);

// The pieces of the loader that `dsmcl replay` shares (one parser for each block):
// An `init` block: {mode: global}, {mode: pose, pose: [x, y, theta],
// sigma: [sx, sy, stheta]} (the pose on free space of `map`), or {mode: first}
// (a log source's first reference pose).
InitSpec parse_init(const world::YamlNode& node, const world::OccupancyGrid& map);
// One entry of `localizers`: `name` ([A-Za-z0-9_+-]+; `default_name` when
// absent, required when there is none), the MclConfig keys, and `init`
// (the entry's own, else `default_init`).
LocalizerSpec parse_localizer(const world::YamlNode& entry, const world::OccupancyGrid& map,
                              const InitSpec& default_init, const std::optional<std::string>& default_name = {});

}  // namespace scenarios
