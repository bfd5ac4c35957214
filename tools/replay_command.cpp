// `dsmcl replay`: the localizers of the simulator runs, unchanged, on a real
// log (CARMEN text log, ROS 1 or ROS 2 bag) against a map_server map: the flags
// become a scenario with a log source (scenarios::log_scenario), run by the
// same loop as `dsmcl run`.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.h"
#include "log_options.h"
#include "interrupt.h"
#include "scenarios/log_source.h"
#include "scenarios/overrides.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "sim/logs/bag_info.h"
#include "world/input_error.h"
#include "world/yaml_reader.h"

namespace fs = std::filesystem;

namespace tools {
namespace {

// --init TEXT: global | first | x,y,theta (the init block of a file is
// scenarios::parse_init's; `first` is resolved when the log is opened).
scenarios::InitSpec parse_init_option(const std::string& text) {
  scenarios::InitSpec init;
  if (text == "global") return init;
  if (text == "first") {
    init.mode = scenarios::InitSpec::Mode::kFirstReference;
    return init;
  }
  init.mode = scenarios::InitSpec::Mode::kPose;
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

int run_replay_command(const ReplayCommandOptions& given) {
  ReplayCommandOptions o = given;
  if (!o.log_positional.empty() && !o.log.empty())
    throw world::InputError("dsmcl replay", 0, "", "expected the log once: as --log FILE or as the argument");
  if (o.log.empty()) o.log = o.log_positional;
  if (o.log.empty()) throw world::InputError("dsmcl replay", 0, "", "expected a log: --log FILE (or the argument)");
  if (o.list) {
    std::fputs(sim::bag_info(o.log).c_str(), stdout);
    return 0;
  }
  if (o.map.empty()) throw world::InputError("dsmcl replay", 0, "", "expected --map FILE (only --list goes without)");
  if (o.out_dir.empty()) throw world::InputError("dsmcl replay", 0, "", "expected --out DIR (only --list goes without)");
  for (const std::string& t : topic_options(o.topics)) o.log_options.push_back(t);
  // The localizer: one entry of a scenario's localizers list, with --set overrides.
  YAML::Node tree = o.localizer.empty() ? YAML::Node(YAML::NodeType::Map) : world::YamlNode::load_file(o.localizer).raw();
  std::vector<scenarios::Override> overrides;
  for (const auto& kv : o.sets) overrides.push_back(scenarios::parse_override(kv));
  scenarios::apply_overrides(tree, overrides);
  // Without --localizer every key comes from --set (or is a default).
  const std::string localizer_source = o.localizer.empty() ? "--set" : o.localizer;
  const world::YamlNode localizer(tree, localizer_source, "");

  // A run over a log is a scenario with a log source: the same one a file's `source:` section describes.
  scenarios::LogRunRequest request;
  fs::path log_path(o.log);
  if (log_path.filename().empty()) log_path = log_path.parent_path();  // a bag folder given as "run/"
  request.name = log_path.stem().string();
  request.seed = o.seed.value_or(1);
  request.source = scenarios::make_log_source(o.log, o.map, options_node(o.log_options), o.calibration, o.marker);
  request.localizer = &localizer;
  // --init replaces the localizer file's init block (a command-line choice
  // wins, as --set does); without either the filter starts global.
  if (!o.init.empty()) request.init = parse_init_option(o.init);
  request.snapshot_interval_s = o.snapshot_interval;
  scenarios::Scenario s;
  try {
    s = scenarios::log_scenario(request);
  } catch (const world::InputError& e) {
    throw scenarios::blame_override(e, overrides, localizer_source);
  }
  const scenarios::InitSpec& init = s.localizers.front().init;
  if (init.mode == scenarios::InitSpec::Mode::kPose && !s.map->is_free(init.pose.translation()))
    throw world::InputError("--init", 0, o.init, "the start pose is not on free space of the map");

  scenarios::RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.overwrite = o.overwrite;
  ro.progress = !o.quiet;
  scenarios::check_out_dir(ro);  // before reading a log that may take seconds
  scenarios::OpenedLog log = scenarios::open_log(s);
  std::printf("dsmcl replay: %s on %s (%zu measurements, %.0f s) -> %s\n", log.source->description().c_str(),
              o.map.c_str(), log.stream->size(), s.duration_s, o.out_dir.c_str());
  std::fflush(stdout);
  ro.stop = install_interrupt_handlers();
  const scenarios::RunResult r = scenarios::run_log(s, log, ro);
  if (r.interrupted) return report_interrupted(r);
  const scenarios::LocalizerSpec& spec = s.localizers.front();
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
  Command c("replay", "Run a localizer on a real log (CARMEN, ROS 1 or ROS 2 bag) against a map",
            [o] { return run_replay_command(*o); });
  c.example("dsmcl replay --log ../shared/data/real/intel_lab/intel-corrected.log --map intel.yaml --init first --out runs/intel");
  c.option("log", o->log_positional, "The log, as --log");
  c.option("--log", o->log, "CARMEN log, ROS 1 bag (.bag), or ROS 2 bag (.mcap, .db3, a folder with metadata.yaml)");
  c.flag("--list", o->list, "Print the bag's topics, types, counts and rates (as ros2 bag info) and stop");
  c.option("--topic", o->topics,
           "A bag's topic of a role, role=NAME: scan, odom, reference (needed when a ROS 2 bag has several of a type), "
           "camera (an image topic; repeatable; default: every one) (repeatable)");
  c.option("--map", o->map, "map_server map YAML (required but with --list)");
  c.option("--localizer", o->localizer, "YAML with the keys of one scenario localizer");
  c.option("--init", o->init,
           "global, first (the log's first reference pose) or x,y,theta; replaces the localizer file's init "
           "(default: that, else global)");
  c.option("--out", o->out_dir, "Run folder (required but with --list)");
  c.option("--seed", o->seed, "Random seed (default 1)");
  c.option("--set", o->sets, "Override a localizer key: key.path=value (repeatable)");
  c.option("--log-option", o->log_options,
           "Log player option key=value (CARMEN: beam_angles, range_max, range_min, corrected_log, "
           "corrupt_lines; bags: scan_topic, odometry, odometry_topic, reference_topic, odom_frame, base_frame, "
           "interpolate_odometry; "
           "every player: odometry_faults={sign_flips: {count: 20, duration: [1, 7]}}, drawn from --seed)");
  c.option("--snapshot-interval", o->snapshot_interval, "Seconds of log time between snapshots");
  c.option("--calibration", o->calibration,
           "Calibration file (dsmcl calibrate) of the cameras of the log's CAMDET / CAMNODET lines or a bag's image "
           "topics, for a localizer with camera_detections");
  c.option("--marker", o->marker,
           "Marker detector file (dsmcl run --write-marker) that finds the robot in a bag's camera images");
  c.flag("--overwrite", o->overwrite, "Replace an existing run folder");
  c.flag("--quiet", o->quiet, "No progress line");
  return c;
}

}  // namespace tools
