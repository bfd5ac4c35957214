#include "scenarios/log_source.h"

#include <filesystem>

#include "cameras/camera_pipeline.h"
#include "cameras/marker_detector.h"
#include "scenarios/scenario.h"
#include "world/input_error.h"
#include "world/input_file.h"
#include "world/random.h"
#include "world/yaml_reader.h"

namespace fs = std::filesystem;

namespace scenarios {
namespace {

bool is_bag(const std::string& path) { return fs::path(path).extension() == ".bag"; }

// ROS 1 or ROS 2: cameras come as images, not CAMDET lines.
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

template <class Player>
std::map<std::string, double> bag_counters(const Player& p) {
  std::map<std::string, double> out = {
      {"log_reordered_measurements", static_cast<double>(p.stats().reordered)},
      {"log_record_time_steps_back", static_cast<double>(p.stats().record_time_steps_back)},
      {"log_odometry_interpolated", static_cast<double>(p.stats().odometry_interpolated)}};
  if (p.stats().images > 0) out["log_camera_frames"] = static_cast<double>(p.stats().images);
  return out;
}

std::map<std::string, double> carmen_counters(const sim::CarmenLogPlayer& p) {
  return {{"log_stamps_adjusted", static_cast<double>(p.stats().stamps_adjusted)},
          {"log_scan_stamps_adjusted", static_cast<double>(p.stats().scan_stamps_adjusted)},
          {"log_corrupt_lines_skipped", static_cast<double>(p.stats().corrupt_lines)},
          {"log_camera_lines", static_cast<double>(p.stats().camera_lines)}};
}

// A bag player's stream with, after each camera frame, what the marker
// detector found in it: the log's MarkerFinding (camera_wiring.h), with a
// detector of its own (a bag's cameras render nothing to train one on).
class DetectedFrames : public sim::MeasurementSource {
 public:
  DetectedFrames(std::unique_ptr<sim::MeasurementSource> player, cameras::MarkerDetector detector)
      : player_(std::move(player)), detector_(std::move(detector)) {}
  std::optional<world::Measurement> next() override {
    if (unexamined_) {
      const world::CameraFrame frame = std::move(*unexamined_);
      unexamined_.reset();
      return world::MarkerObservation{frame.stamp, frame.camera_id, detector_.detect(frame.image)};
    }
    std::optional<world::Measurement> m = player_->next();
    if (m)
      if (const auto* frame = std::get_if<world::CameraFrame>(&*m)) unexamined_ = *frame;
    return m;
  }
  std::string description() const override { return player_->description(); }

 private:
  std::unique_ptr<sim::MeasurementSource> player_;
  cameras::MarkerDetector detector_;
  std::optional<world::CameraFrame> unexamined_;  // the frame just handed on (its pixels shared), examined next
};

// Either bag player, its faults drawn from the run's seed, its frames
// through the marker file's detector.
template <class Player, class Options>
PlayedLog play_bag(const LogSourceSpec& spec, Options options, std::uint64_t seed, bool need_marker,
                   const std::function<cameras::MarkerDetector()>& train) {
  options.odometry_faults_seed = seed;  // injected faults are drawn from the run's seed
  auto player = std::make_unique<Player>(spec.log, options);
  PlayedLog out;
  out.stream = &player->measurements();
  out.counters = bag_counters(*player);
  if (options.odometry_faults.any()) {
    out.counters["log_odometry_faulty"] = static_cast<double>(player->stats().odometry_faulty);
    out.counters["log_odometry_dropped"] = static_cast<double>(player->stats().odometry_dropped);
  }
  for (const sim::BagCamera& c : player->cameras()) out.image_sizes[c.id] = {c.width, c.height};
  out.camera_messages = player->stats().images;
  if (player->cameras().empty()) {
    out.source = std::move(player);
  } else if (spec.marker.empty() && train) {
    out.source = std::make_unique<DetectedFrames>(std::move(player), train());
  } else if (spec.marker.empty()) {
    if (need_marker)
      throw world::InputError(spec.log, 0, player->cameras().front().topic,
                              "camera images to find the robot in need --marker FILE (a marker detector: dsmcl run "
                              "--write-marker)");
    player->set_decode_images(false);
    out.source = std::move(player);
  } else {
    out.source = std::make_unique<DetectedFrames>(std::move(player), cameras::MarkerDetector::load(spec.marker));
  }
  return out;
}

}  // namespace

PlayedLog play_log(const LogSourceSpec& spec, std::uint64_t seed, bool need_marker,
                   const std::function<cameras::MarkerDetector()>& train) {
  if (const auto* bag = std::get_if<sim::RosBagOptions>(&spec.player))
    return play_bag<sim::RosBagPlayer>(spec, *bag, seed, need_marker, train);
  if (const auto* bag = std::get_if<sim::Ros2BagOptions>(&spec.player))
    return play_bag<sim::Ros2BagPlayer>(spec, *bag, seed, need_marker, train);
  sim::CarmenLogOptions options = std::get<sim::CarmenLogOptions>(spec.player);
  options.odometry_faults_seed = seed;
  auto player = std::make_unique<sim::CarmenLogPlayer>(spec.log, options);
  PlayedLog out;
  out.stream = &player->measurements();
  out.counters = carmen_counters(*player);
  if (options.odometry_faults.any()) {
    out.counters["log_odometry_faulty"] = static_cast<double>(player->stats().odometry_faulty);
    out.counters["log_odometry_dropped"] = static_cast<double>(player->stats().odometry_dropped);
  }
  out.camera_messages = player->stats().camera_lines;
  out.source = std::move(player);
  return out;
}


LogSourceSpec make_log_source(const std::string& log, const std::string& map, const world::YamlNode& options,
                              const std::string& calibration, const std::string& marker) {
  LogSourceSpec spec;
  spec.log = log;
  spec.map = map;
  spec.calibration = calibration;
  spec.marker = marker;
  if (!marker.empty() && !is_any_bag(log))
    throw world::InputError(marker, 0, "", "a marker detector finds the robot in a bag's camera images; a CARMEN log has "
                                           "none (its CAMDET lines are detections already)");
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
  node.allow_only({"log", "map", "options", "calibration", "marker"});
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
  const std::string marker = node.has("marker") ? node["marker"].resolve_path(node["marker"].as_string()) : "";
  if (!marker.empty() && !is_any_bag(log_path))
    node["marker"].fail("a marker detector finds the robot in a bag's camera images; a CARMEN log has none");
  const world::YamlNode options =
      node.has("options") ? node["options"] : world::YamlNode::load_string("{}", node.file());
  return make_log_source(log_path, map.resolve_path(map.as_string()), options, calibration, marker);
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
  // Without a marker file, a detector trained on the calibration file's
  // cameras looking at the map (cameras::train_detector_for_log).
  std::function<cameras::MarkerDetector()> train;
  if (out.calibration)
    train = [&] { return cameras::train_detector_for_log(*out.calibration, *s.map, world::derive_seed(s.seed, "detector")); };
  PlayedLog played = play_log(spec, s.seed, out.calibration.has_value(), train);
  out.source = std::move(played.source);
  out.stream = played.stream;
  out.counters = std::move(played.counters);
  const std::vector<world::Measurement>& stream = *out.stream;
  if (stream.empty()) throw world::InputError(spec.log, 0, "", "the log holds no measurements");
  if (out.calibration && is_any_bag(spec.log) && played.image_sizes.empty())
    throw world::InputError(spec.calibration, 0, "",
                            "a calibration file is for the cameras of a log: the bag has no image topics "
                            "(sensor_msgs/Image, CompressedImage)");
  if (out.calibration) {
    for (const auto& m : stream)
      if (const auto* seen = std::get_if<world::MarkerObservation>(&m); seen && !out.calibration->find(seen->camera_id))
        throw world::InputError(spec.calibration, 0, seen->camera_id,
                                "the log has camera lines of this camera, which the calibration file does not name");
    for (const auto& [id, size] : played.image_sizes)
      if (!out.calibration->find(id))
        throw world::InputError(spec.calibration, 0, id,
                                "the bag has camera images of this camera, which the calibration file does not name");
  }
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
