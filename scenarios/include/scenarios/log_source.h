#pragma once
// A run over a recorded log is a scenario whose source is the log (its
// `source:` section; `dsmcl replay` builds the same from its flags): the
// log's player (CARMEN text log, ROS 1 or ROS 2 bag) takes the simulator's place,
// the localizers run against a map_server map, and the log's camera lines
// go through the cameras of a calibration file. Nothing after the source
// knows which one it has (DESIGN.md).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cameras/calibration_file.h"
#include "cameras/marker_detector.h"
#include "sim/logs/carmen_log.h"
#include "sim/logs/ros2_bag_player.h"
#include "sim/logs/ros_bag_player.h"
#include "sim/source.h"
#include "world/measurements.h"

namespace world {
class YamlNode;
}

namespace scenarios {

struct Scenario;

struct LogSourceSpec {
  std::string log;  // CARMEN log, ROS 1 bag (.bag), or ROS 2 bag (.mcap, .db3, a folder with metadata.yaml)
  std::string map;  // the map_server YAML the localizers use
  // The player's options (sim::load_carmen_log_options, load_ros_bag_options,
  // load_ros2_bag_options), the odometry faults' seed still to be set from the run's.
  std::variant<sim::CarmenLogOptions, sim::RosBagOptions, sim::Ros2BagOptions> player;
  // The cameras of the log's CAMDET / CAMNODET lines or of a bag's image
  // topics (dsmcl calibrate); empty: none.
  std::string calibration;
  // The marker detector (cameras::MarkerDetector::save; dsmcl run
  // --write-marker) that finds the robot in a bag's camera images; empty: none.
  std::string marker;
};

// `source:` {log: FILE, map: FILE, options: {the player's keys}, calibration:
// FILE, marker: FILE}, paths relative to the file that holds them; strict (unknown keys,
// a missing file, options of the other player are world::InputError).
LogSourceSpec parse_log_source(const world::YamlNode& node);
// The same from its parts (`dsmcl replay`): `options` the player's keys.
LogSourceSpec make_log_source(const std::string& log, const std::string& map, const world::YamlNode& options,
                              const std::string& calibration, const std::string& marker = "");

// A log's player as a source of camera observations: a CARMEN log's
// CAMDET / CAMNODET lines as they are; a bag's camera frames each followed
// by what `marker`'s detector found in it (a world::MarkerObservation, as
// scenarios::MarkerFinding does for rendered frames), or without a marker
// file `train`'s detector. Without either a bag's frames are left out of
// the stream.
struct PlayedLog {
  std::unique_ptr<sim::MeasurementSource> source;
  const std::vector<world::Measurement>* stream = nullptr;  // the player's (frames without pixels, no observations)
  std::map<std::string, std::pair<int, int>> image_sizes;   // a bag's cameras: width, height (pixels)
  std::size_t camera_messages = 0;                          // CAMDET / CAMNODET lines, or a bag's images
  std::map<std::string, double> counters;                   // summary.json's log_* numbers
};
// Throws world::InputError for a bad log or marker file, and for a bag
// with images but neither a marker file nor `train` when `need_marker`.
PlayedLog play_log(const LogSourceSpec& spec, std::uint64_t seed, bool need_marker,
                   const std::function<cameras::MarkerDetector()>& train = {});

// The log opened for a run: its player (the whole log read and checked),
// what the player had to mend, for summary.json, and the calibration file.
struct OpenedLog {
  std::unique_ptr<sim::MeasurementSource> source;
  const std::vector<world::Measurement>* stream = nullptr;  // every measurement, in order
  std::map<std::string, double> counters;                   // summary.json's log_* numbers
  std::optional<cameras::CalibrationFile> calibration;
};

// Opens `scenario`'s log (its odometry faults drawn from the scenario's
// seed) and completes the scenario from it: duration_s is the log's span,
// and `init: first` becomes the log's first reference pose. Throws
// world::InputError for a log that cannot be read or holds nothing, camera
// lines of a camera the calibration file lacks, localizers that weigh
// camera detections without a calibration file, and a first reference pose
// that is missing or off the map's free space.
OpenedLog open_log(Scenario& scenario);

}  // namespace scenarios
