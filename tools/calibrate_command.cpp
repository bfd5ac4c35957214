// `dsmcl calibrate`: the robot calibrates the cameras itself (issue 12).
// From a scenario: its world and cameras with the generated calibration
// drive. From a CARMEN log: its CAMDET lines with its reference poses (or the
// robot's own estimate against a map). Writes one calibration file and prints
// the three methods side by side.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "cameras/visibility.h"
#include "commands.h"
#include "scenarios/scenario.h"
#include "scenarios/self_calibration.h"
#include "sim/logs/carmen_log.h"
#include "world/atomic_file.h"
#include "world/input_error.h"
#include "world/map_server.h"

namespace fs = std::filesystem;

namespace tools {
namespace {

std::string figure(const std::optional<double>& v, const char* fmt) {
  if (!v) return "-";
  char b[48];
  std::snprintf(b, sizeof b, fmt, *v);
  return b;
}

void print_table(const cameras::CalibrationFile& f) {
  std::printf("%-10s %6s %-12s %12s %12s %9s %9s  %s\n", "camera", "pairs", "method", "reproj. RMS", "floor RMS",
              "fx", "k1", "position");
  for (const auto& c : f.cameras) {
    for (const auto& m : c.comparison) {
      const bool used = m.method == c.method;
      const std::string name = used ? m.method + " *" : m.method;
      if (!m.error.empty()) {
        std::printf("%-10s %6zu %-12s failed: %s\n", c.name.c_str(), c.pairs, name.c_str(), m.error.c_str());
        continue;
      }
      std::printf("%-10s %6zu %-12s %9.3f px %10s %9.2f %9.4f  (%.3f, %.3f, %.3f)\n", c.name.c_str(), c.pairs,
                  name.c_str(), m.reprojection_rms_px, figure(m.floor_rms_m, "%.4f m").c_str(), m.fx, m.k1,
                  m.position.x(), m.position.y(), m.position.z());
    }
    if (c.outliers > 0)
      std::printf("%-10s %zu pairs dropped: more than %.0f px from the camera the others give\n", "", c.outliers,
                  scenarios::SelfCalibrationOptions{}.outlier_threshold_px);
    const auto& d = c.detection_model;
    std::printf("%-10s detection model: %s (held-out log-likelihood per detection: gaussian %s, projected %s; %zu "
                "detections)\n",
                "", cameras::kind_name(d.kind).c_str(), figure(c.heldout_gaussian, "%.3f").c_str(),
                figure(c.heldout_projected, "%.3f").c_str(), c.detection_samples);
    if (d.kind == cameras::DetectionModel::Kind::kGaussian)
      std::printf("%-10s   mean (%.4f, %.4f) m, sd (%.4f, %.4f) m, correlation %.2f\n", "", d.mean.x(), d.mean.y(),
                  std::sqrt(d.covariance(0, 0)), std::sqrt(d.covariance(1, 1)),
                  d.covariance(0, 1) / std::sqrt(d.covariance(0, 0) * d.covariance(1, 1)));
    else
      std::printf("%-10s   pixel sigma %.3f px through the camera, plus %.4f m on the floor\n", "", d.pixel_sigma_px,
                  d.floor_sigma_m);
  }
  std::printf("(* the method whose camera is written; floor RMS against the simulator's true camera)\n");
}

// "id=WIDTHxHEIGHT" for a log's cameras (CAMDET lines carry no image size).
std::map<std::string, std::pair<int, int>> parse_sizes(const std::vector<std::string>& items) {
  std::map<std::string, std::pair<int, int>> out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (eq == std::string::npos || eq == 0 ||
        std::sscanf(item.c_str() + eq + 1, "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 16 || h < 16 ||
        w > 4096 || h > 4096)
      throw world::InputError("--camera-size", 0, item, "expected id=WIDTHxHEIGHT, e.g. west=480x360");
    out[item.substr(0, eq)] = {w, h};
  }
  return out;
}

scenarios::SelfCalibrationOptions options_from(const CalibrateCommandOptions& o) {
  scenarios::SelfCalibrationOptions opt;
  const auto source = cameras::parse_pose_source(o.pose_source);
  if (!source) throw world::InputError("--pose-source", 0, o.pose_source, "expected truth or estimate");
  opt.collector.pose_source = *source;
  const auto method = cameras::parse_method(o.method);
  if (!method) throw world::InputError("--method", 0, o.method, "expected tsai, opencv or homography");
  opt.method = *method;
  if (o.pairs < static_cast<int>(opt.calibration.min_pairs))
    throw world::InputError("--pairs", 0, std::to_string(o.pairs),
                            "expected at least " + std::to_string(opt.calibration.min_pairs) + " pairs (the calibration's minimum)");
  opt.collector.pairs.target_pairs = static_cast<std::size_t>(o.pairs);
  if (!(o.spacing >= 0.0)) throw world::InputError("--spacing", 0, std::to_string(o.spacing), "expected metres >= 0");
  opt.collector.pairs.min_spacing_m = o.spacing;
  if (!(o.marker_height > 0.0 && o.marker_height <= 10.0))
    throw world::InputError("--marker-height", 0, std::to_string(o.marker_height), "expected metres in (0, 10]");
  opt.collector.marker_height = o.marker_height;
  opt.progress = !o.quiet;
  return opt;
}

void check_out_file(const std::string& path, bool overwrite) {
  if (fs::is_directory(path)) throw world::InputError(path, 0, "", "expected a file to write, found a folder");
  if (fs::exists(path) && !overwrite)
    throw world::InputError(path, 0, "", "file exists (use --overwrite or another name)");
}

cameras::CalibrationFile from_scenario(const CalibrateCommandOptions& o, scenarios::SelfCalibrationOptions opt) {
  scenarios::LoadOptions lo;
  lo.overrides = o.sets;
  lo.seed = o.seed;
  const scenarios::Scenario s = scenarios::load_scenario(o.scenario, lo);
  std::printf("dsmcl calibrate: %s (seed %llu), pose source %s, %zu pairs %.2f m apart per camera\n", s.name.c_str(),
              static_cast<unsigned long long>(s.seed), o.pose_source.c_str(), opt.collector.pairs.target_pairs,
              opt.collector.pairs.min_spacing_m);
  std::fflush(stdout);
  std::ostringstream log;
  sim::CarmenLogWriter writer(log);
  const cameras::Collection c =
      scenarios::collect_from_simulation(s, o.cameras, opt, o.record_log.empty() ? nullptr : &writer);
  if (!o.record_log.empty()) {
    world::write_file_atomically(o.record_log, log.str());
    std::printf("wrote the drive's log to %s\n", o.record_log.c_str());
  }
  std::printf("calibration drive: %.1f simulated s in %.1f wall s\n", c.sim_seconds, c.wall_seconds);
  for (const auto& n : c.notes) std::printf("note: %s\n", n.c_str());
  std::map<std::string, cameras::PinholeCamera> truth;
  for (const auto& cam : s.cameras) truth.emplace(cam.id, cam.camera());
  return cameras::calibrate_collection(c, truth, &s.geometry, opt, o.scenario);
}

cameras::CalibrationFile from_log(const CalibrateCommandOptions& o, const scenarios::SelfCalibrationOptions& opt) {
  const auto sizes = parse_sizes(o.camera_sizes);
  if (sizes.empty())
    throw world::InputError("--camera-size", 0, "", "expected id=WIDTHxHEIGHT for each camera of the log");
  sim::CarmenLogPlayer player(o.log);
  std::unique_ptr<localization::Mcl> localizer;
  if (opt.collector.pose_source == cameras::PoseSource::kEstimate) {
    if (o.map.empty()) throw world::InputError("--map", 0, "", "the estimate pose source on a log needs --map");
    auto map = std::make_shared<const world::OccupancyGrid>(world::load_map_server(o.map));
    localizer = std::make_unique<localization::Mcl>(scenarios::calibration_tracking_config({}), map, 1);
    // Tracking from a known start: the log's first reference pose.
    const world::GroundTruth* first = nullptr;
    for (const auto& m : player.measurements())
      if ((first = std::get_if<world::GroundTruth>(&m))) break;
    if (!first) throw world::InputError(o.log, 0, "", "the log has no reference pose (TRUEPOS) to start the estimate from");
    const Eigen::Vector3d sigma(0.05, 0.05, 0.02);
    localizer->initialize_gaussian(first->pose, sigma.cwiseProduct(sigma).asDiagonal());
  }
  std::printf("dsmcl calibrate: %s (%zu camera lines), pose source %s\n", o.log.c_str(), player.stats().camera_lines,
              o.pose_source.c_str());
  const cameras::Collection c = scenarios::collect_from_log(player, sizes, opt, std::move(localizer));
  return cameras::calibrate_collection(c, {}, nullptr, opt, o.log);
}

}  // namespace

int run_calibrate_command(const CalibrateCommandOptions& o) {
  if (o.scenario.empty() == o.log.empty())
    throw world::InputError("dsmcl calibrate", 0, "", "expected a scenario file or --log FILE (one of them)");
  if (!o.log.empty() && (!o.cameras.empty() || !o.sets.empty() || o.seed))
    throw world::InputError("dsmcl calibrate", 0, "", "--camera, --set and --seed go with a scenario, not with --log");
  if (o.log.empty() && (!o.camera_sizes.empty() || !o.map.empty()))
    throw world::InputError("dsmcl calibrate", 0, "", "--camera-size and --map go with --log, not with a scenario");
  scenarios::SelfCalibrationOptions opt = options_from(o);
  check_out_file(o.out, o.overwrite);
  if (!o.record_log.empty()) {
    if (!o.log.empty()) throw world::InputError("--record-log", 0, "", "goes with a scenario, not with --log");
    check_out_file(o.record_log, o.overwrite);
  }
  const cameras::CalibrationFile f = o.log.empty() ? from_scenario(o, opt) : from_log(o, opt);
  print_table(f);
  cameras::write_calibration_file(o.out, f);
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

Command calibrate_command() {
  auto o = std::make_shared<CalibrateCommandOptions>();
  Command c("calibrate",
            "Calibrate the cameras from the robot: a scenario's calibration drive, or a log's CAMDET lines",
            [o] { return run_calibrate_command(*o); });
  c.example("dsmcl calibrate scenarios/office_cameras.yaml --out calibration.yaml");
  c.option("scenario", o->scenario, "Scenario YAML (or use --log)");
  c.option("--log", o->log, "CARMEN log with CAMDET lines and reference poses (TRUEPOS)");
  c.option("--out", o->out, "Calibration YAML to write").required();
  c.option("--pose-source", o->pose_source, "Where the robot's position comes from: truth or estimate").show_default();
  c.option("--method", o->method, "Method whose camera is written: tsai, opencv, homography").show_default();
  c.option("--camera", o->cameras, "Scenario: a camera to calibrate (repeatable; default all)");
  c.option("--camera-size", o->camera_sizes, "Log: id=WIDTHxHEIGHT for each camera (repeatable)");
  c.option("--map", o->map, "Log with --pose-source estimate: map_server map YAML");
  c.option("--record-log", o->record_log, "Scenario: also write the drive as a CARMEN log (CAMDET lines)");
  c.option("--seed", o->seed, "Replace the scenario's seed");
  c.option("--set", o->sets, "Override a scenario key: key.path=value (repeatable)");
  c.option("--pairs", o->pairs, "Pairs per camera").show_default();
  c.option("--spacing", o->spacing, "Metres between kept pairs").show_default();
  c.option("--marker-height", o->marker_height, "Log: height of the marker plane, metres (a scenario knows its robot's)")
      .show_default();
  c.flag("--overwrite", o->overwrite, "Replace an existing calibration file");
  c.flag("--quiet", o->quiet, "No progress line");
  return c;
}

}  // namespace tools
