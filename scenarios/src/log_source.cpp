#include "scenarios/log_source.h"

#include <filesystem>

#include "scenarios/scenario.h"
#include "world/input_error.h"
#include "world/input_file.h"
#include "world/yaml_reader.h"

namespace fs = std::filesystem;

namespace scenarios {
namespace {

bool is_bag(const std::string& path) { return fs::path(path).extension() == ".bag"; }

// ROS 1 or ROS 2: neither has camera lines.
bool is_any_bag(const std::string& path) { return is_bag(path) || sim::Ros2Bag::is_ros2_bag(path); }

// The filter starts at the first measurement and applies all odometry from
// there, so it starts at the first reference pose moved back by the
// odometry before it: the Intel log drives 0.6 m before its first scan (and
// first reference pose), which the filter otherwise added on top.
std::optional<world::Pose2> first_reference_pose(const std::vector<world::Measurement>& stream) {
  const world::OdometryReading* first_odometry = nullptr;
  const world::OdometryReading* last_odometry = nullptr;
  for (const auto& m : stream) {
    if (auto* od = std::get_if<world::OdometryReading>(&m)) {
      if (!first_odometry) first_odometry = od;
      last_odometry = od;
    } else if (auto* gt = std::get_if<world::GroundTruth>(&m)) {
      if (!first_odometry) return gt->pose;
      return gt->pose.compose(first_odometry->pose.between(last_odometry->pose).inverse());
    }
  }
  return std::nullopt;
}

// The player of either kind, its faults drawn from the run's seed, with
// the counters both kinds keep.
template <class Player, class Options>
OpenedLog open_with(const std::string& log, Options options, std::uint64_t seed,
                    std::map<std::string, double> (*counters_of)(const Player&)) {
  options.odometry_faults_seed = seed;  // injected faults are drawn from the run's seed
  auto player = std::make_unique<Player>(log, options);
  OpenedLog out;
  out.stream = &player->measurements();
  out.counters = counters_of(*player);
  if (options.odometry_faults.any()) {
    out.counters["log_odometry_faulty"] = static_cast<double>(player->stats().odometry_faulty);
    out.counters["log_odometry_dropped"] = static_cast<double>(player->stats().odometry_dropped);
  }
  out.source = std::move(player);
  return out;
}

template <class Player>
std::map<std::string, double> bag_counters(const Player& p) {
  return {{"log_reordered_measurements", static_cast<double>(p.stats().reordered)},
          {"log_record_time_steps_back", static_cast<double>(p.stats().record_time_steps_back)},
          {"log_odometry_interpolated", static_cast<double>(p.stats().odometry_interpolated)}};
}

std::map<std::string, double> carmen_counters(const sim::CarmenLogPlayer& p) {
  return {{"log_stamps_adjusted", static_cast<double>(p.stats().stamps_adjusted)},
          {"log_scan_stamps_adjusted", static_cast<double>(p.stats().scan_stamps_adjusted)},
          {"log_corrupt_lines_skipped", static_cast<double>(p.stats().corrupt_lines)},
          {"log_camera_lines", static_cast<double>(p.stats().camera_lines)}};
}

OpenedLog open_player(const LogSourceSpec& spec, std::uint64_t seed) {
  if (const auto* bag = std::get_if<sim::RosBagOptions>(&spec.player))
    return open_with<sim::RosBagPlayer>(spec.log, *bag, seed, bag_counters<sim::RosBagPlayer>);
  if (const auto* bag = std::get_if<sim::Ros2BagOptions>(&spec.player))
    return open_with<sim::Ros2BagPlayer>(spec.log, *bag, seed, bag_counters<sim::Ros2BagPlayer>);
  return open_with<sim::CarmenLogPlayer>(spec.log, std::get<sim::CarmenLogOptions>(spec.player), seed,
                                         carmen_counters);
}

}  // namespace

LogSourceSpec make_log_source(const std::string& log, const std::string& map, const world::YamlNode& options,
                              const std::string& calibration) {
  LogSourceSpec spec;
  spec.log = log;
  spec.map = map;
  spec.calibration = calibration;
  if (is_any_bag(log) && !calibration.empty())
    throw world::InputError(calibration, 0, "", "camera lines come from CARMEN logs (CAMDET / CAMNODET); a bag has none");
  if (is_bag(log)) {
    spec.player = sim::load_ros_bag_options(options);
  } else if (sim::Ros2Bag::is_ros2_bag(log)) {
    spec.player = sim::load_ros2_bag_options(options);
  } else {
    spec.player = sim::load_carmen_log_options(options);
  }
  return spec;
}

LogSourceSpec parse_log_source(const world::YamlNode& node) {
  node.expect_map();
  node.allow_only({"log", "map", "options", "calibration"});
  const world::YamlNode log = node["log"], map = node["map"];
  // Checked here, so the error names this file's line and key.
  const std::string log_path = log.resolve_path(log.as_string());
  try {
    // A ROS 2 bag may be a folder (metadata.yaml and its files).
    if (!sim::Ros2Bag::is_ros2_bag(log_path) || !fs::is_directory(log_path))
      world::check_input_file(log_path, "a CARMEN log, a ROS 1 bag (.bag) or a ROS 2 bag (.mcap, .db3, a bag folder)");
  } catch (const world::InputError& e) {
    log.fail(e.what());
  }
  const std::string calibration =
      node.has("calibration") ? node["calibration"].resolve_path(node["calibration"].as_string()) : "";
  if (!calibration.empty() && is_any_bag(log_path))
    node["calibration"].fail("camera lines come from CARMEN logs (CAMDET / CAMNODET); a bag has none");
  const world::YamlNode options =
      node.has("options") ? node["options"] : world::YamlNode::load_string("{}", node.file());
  return make_log_source(log_path, map.resolve_path(map.as_string()), options, calibration);
}

OpenedLog open_log(Scenario& s) {
  const LogSourceSpec& spec = *s.log;
  // Camera detections need the cameras that turn the log's pixels into floor
  // positions: a calibration file (dsmcl calibrate).
  for (const auto& l : s.localizers)
    if ((l.cameras.positive || l.cameras.negative) && spec.calibration.empty())
      throw world::InputError(s.file, 0, "localizers." + l.name + ".camera_detections",
                              "weighing camera detections needs --calibration FILE (source.calibration in a scenario): "
                              "the cameras of the log's CAMDET lines");
  OpenedLog out;
  if (!spec.calibration.empty()) out.calibration = cameras::load_calibration_file(spec.calibration);
  OpenedLog played = open_player(spec, s.seed);
  out.source = std::move(played.source);
  out.stream = played.stream;
  out.counters = std::move(played.counters);
  const std::vector<world::Measurement>& stream = *out.stream;
  if (stream.empty()) throw world::InputError(spec.log, 0, "", "the log holds no measurements");
  if (out.calibration)
    for (const auto& m : stream)
      if (const auto* seen = std::get_if<world::MarkerObservation>(&m); seen && !out.calibration->find(seen->camera_id))
        throw world::InputError(spec.calibration, 0, seen->camera_id,
                                "the log has camera lines of this camera, which the calibration file does not name");
  for (auto& l : s.localizers) {
    if (l.init.mode != InitSpec::Mode::kFirstReference) continue;
    const std::optional<world::Pose2> first = first_reference_pose(stream);
    if (!first) throw world::InputError(spec.log, 0, "init", "first: the log has no reference poses (use global or a pose)");
    if (!s.map->is_free(first->translation()))
      throw world::InputError(spec.log, 0, "init", "first: the log's first reference pose is not on free space of the map");
    l.init.mode = InitSpec::Mode::kPose;
    l.init.pose = *first;
  }
  s.duration_s = world::stamp_of(stream.back()) - world::stamp_of(stream.front());
  return out;
}

}  // namespace scenarios
