// `dsmcl replay`: the localizers of the simulator runs, unchanged, on a real
// log (CARMEN text log or ROS 1 bag) against a map_server map.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "cameras/calibration_file.h"
#include "interrupt.h"
#include "scenarios/camera_pipeline.h"
#include "scenarios/overrides.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "sim/logs/carmen_log.h"
#include "sim/logs/ros_bag_player.h"
#include "world/input_error.h"
#include "world/map_server.h"
#include "world/yaml_reader.h"

namespace fs = std::filesystem;

namespace tools {
namespace {

// "key=value" options as a YAML mapping, for the players' strict loaders.
world::YamlNode options_node(const std::vector<std::string>& kvs) {
  std::string text;
  for (const auto& kv : kvs) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw world::InputError("--log-option", 0, kv, "expected key=value");
    text += kv.substr(0, eq) + ": " + kv.substr(eq + 1) + "\n";
  }
  return world::YamlNode::load_string(text.empty() ? "{}" : text, "--log-option");
}

// Opens the player; `counters` gets what it had to fix in the log (stamps
// that went backwards, corrupt lines), for summary.json; `camera_lines` the
// log's CAMDET / CAMNODET lines (a CARMEN log's; a bag has none).
std::unique_ptr<sim::MeasurementSource> open_log(const ReplayCommandOptions& o,
                                                 const std::vector<world::Measurement>** stream,
                                                 std::map<std::string, double>& counters,
                                                 std::vector<sim::PixelDetection>& camera_lines) {
  const world::YamlNode opts = options_node(o.log_options);
  // Injected odometry faults are drawn from the run's seed.
  const std::uint64_t seed = static_cast<std::uint64_t>(o.seed.value_or(1));
  if (fs::path(o.log).extension() == ".bag") {
    if (!o.calibration.empty())
      throw world::InputError("--calibration", 0, o.calibration,
                              "camera lines come from CARMEN logs (CAMDET / CAMNODET); a bag has none");
    sim::RosBagOptions bag_options = sim::load_ros_bag_options(opts);
    bag_options.odometry_faults_seed = seed;
    auto p = std::make_unique<sim::RosBagPlayer>(o.log, bag_options);
    *stream = &p->measurements();
    counters["log_reordered_measurements"] = static_cast<double>(p->stats().reordered);
    counters["log_record_time_steps_back"] = static_cast<double>(p->stats().record_time_steps_back);
    counters["log_odometry_interpolated"] = static_cast<double>(p->stats().odometry_interpolated);
    if (bag_options.odometry_faults.any()) {
      counters["log_odometry_faulty"] = static_cast<double>(p->stats().odometry_faulty);
      counters["log_odometry_dropped"] = static_cast<double>(p->stats().odometry_dropped);
    }
    return p;
  }
  sim::CarmenLogOptions carmen_options = sim::load_carmen_log_options(opts);
  carmen_options.odometry_faults_seed = seed;
  auto p = std::make_unique<sim::CarmenLogPlayer>(o.log, carmen_options);
  *stream = &p->measurements();
  counters["log_stamps_adjusted"] = static_cast<double>(p->stats().stamps_adjusted);
  counters["log_scan_stamps_adjusted"] = static_cast<double>(p->stats().scan_stamps_adjusted);
  counters["log_corrupt_lines_skipped"] = static_cast<double>(p->stats().corrupt_lines);
  camera_lines = p->pixel_detections();
  std::stable_sort(camera_lines.begin(), camera_lines.end(),
                   [](const sim::PixelDetection& a, const sim::PixelDetection& b) { return a.stamp < b.stamp; });
  counters["log_camera_lines"] = static_cast<double>(camera_lines.size());
  if (carmen_options.odometry_faults.any()) {
    counters["log_odometry_faulty"] = static_cast<double>(p->stats().odometry_faulty);
    counters["log_odometry_dropped"] = static_cast<double>(p->stats().odometry_dropped);
  }
  return p;
}

// --init TEXT: global | first | x,y,theta (the init block of a file is
// scenarios::parse_init's).
scenarios::InitSpec parse_init_option(const std::string& text, const std::vector<world::Measurement>& stream) {
  scenarios::InitSpec init;
  if (text == "global") return init;
  init.mode = scenarios::InitSpec::Mode::kPose;
  if (text == "first") {
    // The filter starts at the first measurement and applies all odometry
    // from there, so start it at the first reference pose moved back by the
    // odometry before it: the Intel log drives 0.6 m before its first scan
    // (and first reference pose), which the filter otherwise added on top.
    const world::OdometryReading* first_odometry = nullptr;
    const world::OdometryReading* last_odometry = nullptr;
    for (const auto& m : stream) {
      if (auto* od = std::get_if<world::OdometryReading>(&m)) {
        if (!first_odometry) first_odometry = od;
        last_odometry = od;
      } else if (auto* gt = std::get_if<world::GroundTruth>(&m)) {
        init.pose = gt->pose;
        if (first_odometry) init.pose = gt->pose.compose(first_odometry->pose.between(last_odometry->pose).inverse());
        return init;
      }
    }
    throw world::InputError("--init", 0, "first", "the log has no reference poses (use global or x,y,theta)");
  }
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double x = std::stod(item, &used);
      // A bad field refuses the whole option ("1x,2,3,4" is not "2,3,4").
      if (used != item.size() || !std::isfinite(x)) {
        v.assign(4, 0.0);
        break;
      }
      v.push_back(x);
    } catch (const std::logic_error&) {
      v.assign(4, 0.0);
      break;
    }
  }
  if (v.size() != 3) throw world::InputError("--init", 0, text, "expected global, first or x,y,theta");
  init.pose = {v[0], v[1], v[2]};
  return init;
}

std::string opt_text(const std::optional<double>& v, const char* fmt) {
  if (!v) return "-";
  char b[48];
  std::snprintf(b, sizeof b, fmt, *v);
  return b;
}

}  // namespace

int run_replay_command(const ReplayCommandOptions& o) {
  scenarios::Scenario s;
  s.file = o.log;
  s.name = fs::path(o.log).stem().string();
  s.seed = o.seed.value_or(1);
  s.map = std::make_shared<const world::OccupancyGrid>(world::load_map_server(o.map));

  // The localizer: one entry of a scenario's localizers list, with --set overrides.
  YAML::Node tree = o.localizer.empty() ? YAML::Node(YAML::NodeType::Map) : world::YamlNode::load_file(o.localizer).raw();
  std::vector<scenarios::Override> overrides;
  for (const auto& kv : o.sets) overrides.push_back(scenarios::parse_override(kv));
  scenarios::apply_overrides(tree, overrides);
  // Without --localizer every key comes from --set (or is a default).
  const std::string localizer_source = o.localizer.empty() ? "--set" : o.localizer;
  const world::YamlNode node(tree, localizer_source, "");
  // The scenario loader's parser for one localizers entry: name checked,
  // config validated, the file's own init block read the same way.
  scenarios::LocalizerSpec spec;
  try {
    spec = scenarios::parse_localizer(node, *s.map, scenarios::InitSpec{}, std::string("mcl"));
  } catch (const world::InputError& e) {
    throw scenarios::blame_override(e, overrides, localizer_source);
  }

  scenarios::RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.overwrite = o.overwrite;
  ro.progress = !o.quiet;
  scenarios::check_out_dir(ro);  // before reading a log that may take seconds

  // Camera detections need the cameras that turn the log's pixels into floor
  // positions: a calibration file (dsmcl calibrate).
  const bool uses_cameras = spec.cameras.positive || spec.cameras.negative;
  if (uses_cameras && o.calibration.empty())
    throw world::InputError(localizer_source, 0, "camera_detections",
                            "weighing camera detections needs --calibration FILE (the cameras of the log's CAMDET lines)");
  std::optional<cameras::CalibrationFile> calibration;
  if (!o.calibration.empty()) calibration = cameras::load_calibration_file(o.calibration);

  const std::vector<world::Measurement>* stream = nullptr;
  std::map<std::string, double> counters;
  std::vector<sim::PixelDetection> camera_lines;
  std::unique_ptr<sim::MeasurementSource> source = open_log(o, &stream, counters, camera_lines);
  if (stream->empty()) throw world::InputError(o.log, 0, "", "the log holds no measurements");
  std::optional<scenarios::CameraPipeline> cameras;
  if (calibration) {
    for (const auto& line : camera_lines)
      if (!calibration->find(line.camera_id))
        throw world::InputError(o.calibration, 0, line.camera_id,
                                "the log has camera lines of this camera, which the calibration file does not name");
    cameras.emplace(*calibration, s.map);
  }
  // --init replaces the localizer file's init block (a command-line choice
  // wins, as --set does); without either the filter starts global.
  if (!o.init.empty()) spec.init = parse_init_option(o.init, *stream);
  if (spec.init.mode == scenarios::InitSpec::Mode::kPose && !s.map->is_free(spec.init.pose.translation()))
    throw world::InputError("--init", 0, o.init, "the start pose is not on free space of the map");
  s.localizers.push_back(spec);
  s.duration_s = world::stamp_of(stream->back()) - world::stamp_of(stream->front());
  s.outputs.snapshot_interval_s = o.snapshot_interval;

  ro.summary_numbers = counters;
  std::printf("dsmcl replay: %s on %s (%zu measurements, %.0f s) -> %s\n", source->description().c_str(),
              o.map.c_str(), stream->size(), s.duration_s, o.out_dir.c_str());
  std::fflush(stdout);
  ro.stop = install_interrupt_handlers();
  const scenarios::RunResult r =
      scenarios::run_source(*source, s, ro, cameras ? &*cameras : nullptr, cameras ? &camera_lines : nullptr);
  if (r.interrupted) return report_interrupted(r);
  const auto& x = r.summaries.at(0);
  const auto percent = [](const std::optional<double>& v) {
    return opt_text(v ? std::optional<double>(100.0 * *v) : std::nullopt, "%.1f %%");
  };
  std::printf("%-12s converged at %s, final error %s, RMSE after convergence %s\n", spec.name.c_str(),
              opt_text(x.converged_at_s, "%.1f s").c_str(),
              opt_text(std::isfinite(x.final_error_m) ? std::optional<double>(x.final_error_m) : std::nullopt, "%.3f m").c_str(),
              opt_text(x.rmse_after_convergence_m, "%.3f m").c_str());
  // Without reference poses, convergence is the estimate staying confident to the end.
  std::printf("%-12s confident from %s; beams within 10 cm: %s after that, %s over the whole run\n", spec.name.c_str(),
              opt_text(x.confident_from_s, "%.1f s").c_str(), percent(x.beams_within_10cm).c_str(),
              percent(x.beams_within_10cm_whole_run).c_str());
  std::printf("%zu scans in %.2f wall s: %.0f scans per second; %s ms per filter update, %s ns per particle-beam, %.0f mean particles\n",
              r.laser_scans, r.wall_seconds, r.laser_scans / std::max(r.wall_seconds, 1e-9),
              opt_text(x.ms_per_update, "%.3f").c_str(), opt_text(x.ns_per_particle_beam, "%.2f").c_str(),
              x.mean_particles);
  std::printf("run folder: %s\n", r.out_dir.c_str());
  return 0;
}

Command replay_command() {
  auto o = std::make_shared<ReplayCommandOptions>();
  Command c("replay", "Run a localizer on a real log (CARMEN or ROS 1 bag) against a map",
            [o] { return run_replay_command(*o); });
  c.option("--log", o->log, "CARMEN log, or ROS 1 bag (.bag)").required();
  c.option("--map", o->map, "map_server map YAML").required();
  c.option("--localizer", o->localizer, "YAML with the keys of one scenario localizer");
  c.option("--init", o->init,
           "global, first (the log's first reference pose) or x,y,theta; replaces the localizer file's init "
           "(default: that, else global)");
  c.option("--out", o->out_dir, "Run folder").required();
  c.option("--seed", o->seed, "Random seed (default 1)");
  c.option("--set", o->sets, "Override a localizer key: key.path=value (repeatable)");
  c.option("--log-option", o->log_options,
           "Log player option key=value (CARMEN: beam_angles, range_max, range_min, corrected_log, "
           "corrupt_lines; bag: scan_topic, odometry, odometry_topic, odom_frame, base_frame, interpolate_odometry; "
           "both: odometry_faults={sign_flips: {count: 20, duration: [1, 7]}}, drawn from --seed)");
  c.option("--snapshot-interval", o->snapshot_interval, "Seconds of log time between snapshots");
  c.option("--calibration", o->calibration,
           "Calibration file (dsmcl calibrate) of the cameras of the log's CAMDET / CAMNODET lines, for a localizer "
           "with camera_detections");
  c.flag("--overwrite", o->overwrite, "Replace an existing run folder");
  c.flag("--quiet", o->quiet, "No progress line");
  return c;
}

}  // namespace tools
