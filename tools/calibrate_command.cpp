// `dsmcl calibrate`: the robot calibrates the cameras itself (issue 12).
// From a scenario: its world and cameras with the generated calibration
// drive. From a CARMEN log: its CAMDET lines with its reference poses (or the
// robot's own estimate against a map). From anyone's pairs: a CSV (issue 32,
// pairs_csv.h). Writes one calibration file, reads it back through the
// strict loader, and prints the three methods side by side.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "cameras/visibility.h"
#include "commands.h"
#include "log_options.h"
#include "pairs_csv.h"
#include "scenarios/log_source.h"
#include "scenarios/scenario.h"
#include "scenarios/self_calibration.h"
#include "sim/logs/carmen_log.h"
#include "world/atomic_file.h"
#include "world/input_error.h"
#include "world/map_server.h"
#include "world/yaml_reader.h"

namespace fs = std::filesystem;

namespace tools {
namespace {

std::string figure(const std::optional<double>& v, const char* fmt) {
  if (!v) return "-";
  char b[48];
  std::snprintf(b, sizeof b, fmt, *v);
  return b;
}

void print_refinement(const cameras::CameraCalibration& c) {
  const char* pad = "";
  if (c.lens_model)
    std::printf("%-10s lens model: %s%s\n", pad, c.lens_model->name().c_str(),
                c.lens_model->principal_point ? "" : " (principal point at the image centre)");
  if (c.model_selection) std::printf("%-10s   chosen by %s\n", pad, c.model_selection->reason.c_str());
  if (c.standard_deviations) {
    const auto& d = *c.standard_deviations;
    const auto g = [](double v) { return figure(std::isfinite(v) ? std::optional<double>(v) : std::nullopt, "%.3g"); };
    std::printf("%-10s   standard deviations of %s (0: held): fx %s px, cx %s px, cy %s px, k1 %s, k2 %s, position (%s, %s, %s) "
                "m; pixel noise %s px\n",
                pad, d.model.c_str(), g(d.fx).c_str(), g(d.cx).c_str(), g(d.cy).c_str(), g(d.k1).c_str(), g(d.k2).c_str(),
                g(d.position.x()).c_str(), g(d.position.y()).c_str(), g(d.position.z()).c_str(),
                g(d.pixel_noise_px).c_str());
  }
  // Which side of the comparison predicts held-out pairs better.
  const cameras::MethodReport* best = nullptr;
  for (const auto& m : c.comparison)
    if (m.error.empty() && m.heldout_rms_px && m.method != "homography" &&
        (!best || *m.heldout_rms_px < *best->heldout_rms_px))
      best = &m;
  bool tie = true;  // to the printed digits
  for (const auto& m : c.comparison)
    if (best && m.error.empty() && m.heldout_rms_px && m.method != "homography" && &m != best)
      tie = tie && std::abs(*m.heldout_rms_px - *best->heldout_rms_px) < 5e-5;
  if (best) {
    std::printf("%-10s   %s", pad, tie ? "held-out error equal to 4 digits:" : ("lower held-out error: " + best->method).c_str());
    for (const auto& m : c.comparison)
      if (m.error.empty() && m.heldout_rms_px && m.method != "homography")
        std::printf(" (%s %.4f px)", m.method.c_str(), *m.heldout_rms_px);
    std::printf("\n");
  }
}

void print_table(const cameras::CalibrationFile& f) {
  std::printf("%-10s %6s %-12s %12s %10s %12s %9s %8s %8s %9s  %s\n", "camera", "pairs", "method", "reproj. RMS",
              "held-out", "floor RMS", "fx", "cx", "cy", "k1", "position");
  for (const auto& c : f.cameras) {
    for (const auto& m : c.comparison) {
      const bool used = m.method == c.method;
      const std::string name = used ? m.method + " *" : m.method;
      if (!m.error.empty()) {
        std::printf("%-10s %6zu %-12s failed: %s\n", c.name.c_str(), c.pairs, name.c_str(), m.error.c_str());
        continue;
      }
      std::printf("%-10s %6zu %-12s %9.3f px %10s %12s %9.2f %8s %8s %9.4f  (%.3f, %.3f, %.3f)\n", c.name.c_str(),
                  c.pairs, name.c_str(), m.reprojection_rms_px, figure(m.heldout_rms_px, "%.3f px").c_str(),
                  figure(m.floor_rms_m, "%.4f m").c_str(), m.fx, figure(m.cx, "%.2f").c_str(),
                  figure(m.cy, "%.2f").c_str(), m.k1, m.position.x(), m.position.y(), m.position.z());
    }
    if (c.outliers > 0)
      std::printf("%-10s %zu pairs dropped: more than %.0f px from the camera the others give\n", "", c.outliers,
                  scenarios::SelfCalibrationOptions{}.outlier_threshold_px);
    print_refinement(c);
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
  std::printf("(* the method whose camera is written; held-out: RMS on pairs left out of the fit, %s; floor RMS "
              "against the simulator's true camera)\n",
              "5-fold cross-validation");
}

// "WIDTHxHEIGHT", 16..4096 each; nothing when it is not one.
std::optional<std::pair<int, int>> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 16 || h < 16 || w > 4096 ||
      h > 4096)
    return std::nullopt;
  return std::make_pair(w, h);
}

// "id=WIDTHxHEIGHT" for a log's cameras (CAMDET lines carry no image size).
std::map<std::string, std::pair<int, int>> parse_sizes(const std::vector<std::string>& items) {
  std::map<std::string, std::pair<int, int>> out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    const auto size = eq == std::string::npos || eq == 0 ? std::nullopt : parse_size(item.substr(eq + 1));
    if (!size) throw world::InputError("--camera-size", 0, item, "expected id=WIDTHxHEIGHT, e.g. west=480x360");
    out[item.substr(0, eq)] = *size;
  }
  return out;
}

// The one of Tsai and OpenCV with the lower held-out RMS on these pairs
// (Tsai when they tie or OpenCV fails; the checks that refuse the pairs are
// calibrate_collection's, with their message).
cameras::CalibrationMethod lower_heldout(const std::vector<cameras::CalibrationPair>& pairs, std::pair<int, int> size,
                                         const scenarios::SelfCalibrationOptions& opt) {
  double best = std::numeric_limits<double>::infinity();
  cameras::CalibrationMethod out = cameras::CalibrationMethod::kTsai;
  for (const auto m : {cameras::CalibrationMethod::kTsai, cameras::CalibrationMethod::kOpenCv}) {
    try {
      const auto r = cameras::calibrate_robust(m, pairs, size.first, size.second, opt.calibration,
                                               opt.outlier_threshold_px, nullptr);
      if (r.heldout_rms_px < best) best = r.heldout_rms_px, out = m;
    } catch (const cameras::CalibrationError&) {
    }
  }
  return out;
}

// calibrate_collection, each camera with the method asked for, or with
// `both` the one of Tsai and OpenCV with the lower held-out error.
cameras::CalibrationFile calibrate_all(const cameras::Collection& c,
                                       const std::map<std::string, cameras::PinholeCamera>& truth,
                                       const world::WorldGeometry* world, const scenarios::SelfCalibrationOptions& opt,
                                       const std::string& source, bool both) {
  cameras::CalibrationFile file;
  if (!both) {
    file = cameras::calibrate_collection(c, truth, world, opt, source);
  } else {
    for (const auto& obs : c.cameras) {
      cameras::Collection one = c;
      one.cameras = {obs};
      scenarios::SelfCalibrationOptions o = opt;
      o.method = lower_heldout(obs.collector.pairs(), c.image_sizes.at(obs.camera), opt);
      const cameras::CalibrationFile f = cameras::calibrate_collection(one, truth, world, o, source);
      if (file.cameras.empty()) file = f;
      else file.cameras.push_back(f.cameras.front());
    }
  }
  return file;
}

scenarios::SelfCalibrationOptions options_from(const CalibrateCommandOptions& o) {
  scenarios::SelfCalibrationOptions opt;
  const auto source = cameras::parse_pose_source(o.pose_source);
  if (!source) throw world::InputError("--pose-source", 0, o.pose_source, "expected truth or estimate");
  opt.collector.pose_source = *source;
  const auto method = cameras::parse_method(o.method);
  if (!method && o.method != "both")
    throw world::InputError("--method", 0, o.method, "expected tsai, opencv, homography or both");
  opt.method = method.value_or(cameras::CalibrationMethod::kTsai);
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
  opt.calibration.separate_fy = o.separate_fy;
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
  return calibrate_all(c, truth, &s.geometry, opt, o.scenario, o.method == "both");
}

cameras::CalibrationFile from_log(const CalibrateCommandOptions& o, const scenarios::SelfCalibrationOptions& opt) {
  // A CARMEN log's CAMDET lines, or a bag's images through the marker file's detector.
  const scenarios::LogSourceSpec spec =
      scenarios::make_log_source(o.log, o.map, options_node(topic_options(o.topics)), "", o.marker);
  scenarios::PlayedLog played = scenarios::play_log(spec, 1, true);
  auto sizes = parse_sizes(o.camera_sizes);
  if (sizes.empty()) sizes = played.image_sizes;  // a bag's cameras know theirs
  if (sizes.empty())
    throw world::InputError("--camera-size", 0, "", "expected id=WIDTHxHEIGHT for each camera of the log");
  std::unique_ptr<localization::Mcl> localizer;
  if (opt.collector.pose_source == cameras::PoseSource::kEstimate) {
    if (o.map.empty()) throw world::InputError("--map", 0, "", "the estimate pose source on a log needs --map");
    auto map = std::make_shared<const world::OccupancyGrid>(world::load_map_server(o.map));
    localizer = std::make_unique<localization::Mcl>(scenarios::calibration_tracking_config({}), map, 1);
    // Tracking from a known start: the log's first reference pose.
    const world::GroundTruth* first = nullptr;
    for (const auto& m : *played.stream)
      if ((first = std::get_if<world::GroundTruth>(&m))) break;
    if (!first)
      throw world::InputError(o.log, 0, "", "the log has no reference pose (TRUEPOS, a pose topic) to start the estimate from");
    const Eigen::Vector3d sigma(0.05, 0.05, 0.02);
    localizer->initialize_gaussian(first->pose, sigma.cwiseProduct(sigma).asDiagonal());
  }
  const bool lines = std::holds_alternative<sim::CarmenLogOptions>(spec.player);
  std::printf("dsmcl calibrate: %s (%zu %s), pose source %s\n", o.log.c_str(), played.camera_messages,
              lines ? "camera lines" : "camera images", o.pose_source.c_str());
  const cameras::Collection c = scenarios::collect_from_log(*played.source, sizes, opt, std::move(localizer));
  return calibrate_all(c, {}, nullptr, opt, o.log, o.method == "both");
}

// Every camera of the CSV as a collection of its pairs (all kept, in file
// order; each also a detection for the detection model), through the same
// calibration as a drive.
cameras::CalibrationFile from_pairs(const CalibrateCommandOptions& o, const scenarios::SelfCalibrationOptions& opt) {
  const auto size = parse_size(o.image_size);
  if (!size) throw world::InputError("--image-size", 0, o.image_size, "expected WIDTHxHEIGHT, e.g. 640x480 (16..4096)");
  const PairsCsv csv = read_pairs_csv(o.from_pairs);
  scenarios::SelfCalibrationOptions pairs_opt = opt;
  pairs_opt.calibration.camera_above_plane = false;  // a target in its own frame: either side
  cameras::Collection c;
  c.marker_height = csv.plane_height;
  c.pose_source = opt.collector.pose_source;  // what the file says the pairs' positions are
  std::size_t total = 0;
  for (const auto& [id, pairs] : csv.cameras) {
    cameras::CameraObservations obs;
    obs.camera = id;
    obs.collector = cameras::PairCollector({0.0, pairs.size()});
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      obs.collector.offer(pairs[i]);
      obs.detections.push_back({static_cast<double>(i), pairs[i].pixel, pairs[i].world.head<2>(), std::nullopt});
    }
    obs.seen = pairs.size();
    total += pairs.size();
    c.image_sizes[id] = *size;
    c.cameras.push_back(std::move(obs));
  }
  std::printf("dsmcl calibrate: %s (%zu pairs, %zu cameras, %dx%d, plane z = %.4g m)\n", o.from_pairs.c_str(), total,
              c.cameras.size(), size->first, size->second, csv.plane_height);
  return calibrate_all(c, {}, nullptr, pairs_opt, o.from_pairs, o.method == "both");
}

}  // namespace

int run_calibrate_command(const CalibrateCommandOptions& o) {
  if (int(!o.scenario.empty()) + int(!o.log.empty()) + int(!o.from_pairs.empty()) != 1)
    throw world::InputError("dsmcl calibrate", 0, "",
                            "expected a scenario file, --log FILE or --from-pairs FILE.csv (one of them)");
  if (o.from_pairs.empty() != o.image_size.empty())
    throw world::InputError("dsmcl calibrate", 0, "", "--image-size goes with --from-pairs (and it needs one)");
  if (!o.from_pairs.empty() && (!o.cameras.empty() || !o.sets.empty() || o.seed || !o.camera_sizes.empty() || !o.marker.empty() || !o.topics.empty() ||
                                !o.map.empty() || !o.record_log.empty() || o.pose_source != "truth"))
    throw world::InputError("dsmcl calibrate", 0, "",
                            "--from-pairs takes --image-size, --method and --out (its world points are the truth)");
  if (!o.log.empty() && (!o.cameras.empty() || !o.sets.empty() || o.seed))
    throw world::InputError("dsmcl calibrate", 0, "", "--camera, --set and --seed go with a scenario, not with --log");
  if (o.log.empty() && o.from_pairs.empty() &&
      (!o.camera_sizes.empty() || !o.map.empty() || !o.marker.empty() || !o.topics.empty()))
    throw world::InputError("dsmcl calibrate", 0, "", "--camera-size, --map, --marker and --topic go with --log, not with a scenario");
  scenarios::SelfCalibrationOptions opt = options_from(o);
  check_out_file(o.out, o.overwrite);
  if (!o.record_log.empty()) {
    if (!o.log.empty()) throw world::InputError("--record-log", 0, "", "goes with a scenario, not with --log");
    check_out_file(o.record_log, o.overwrite);
  }
  const cameras::CalibrationFile f =
      !o.from_pairs.empty() ? from_pairs(o, opt) : o.log.empty() ? from_scenario(o, opt) : from_log(o, opt);
  print_table(f);
  // What a run will load: the strict loader must take it, or nothing is
  // left at --out (a camera calibrated off its own image is refused there).
  const std::string trial = o.out + ".tmp.yaml";
  cameras::write_calibration_file(trial, f);
  try {
    cameras::load_calibration_file(trial);
  } catch (const world::InputError& e) {
    fs::remove(trial);
    throw world::InputError(o.out, e.line(), e.key(), e.expected() + " (the calibration found; not written)");
  }
  fs::rename(trial, o.out);
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

Command calibrate_command() {
  auto o = std::make_shared<CalibrateCommandOptions>();
  Command c("calibrate",
            "Calibrate the cameras from the robot (a scenario's calibration drive, a log's CAMDET lines) or from pairs",
            [o] { return run_calibrate_command(*o); });
  c.example("dsmcl calibrate scenarios/office_cameras.yaml --out calibration.yaml");
  c.option("scenario", o->scenario, "Scenario YAML (or use --log)");
  c.option("--log", o->log,
           "CARMEN log with CAMDET lines, or a bag with camera images (with --marker), and reference poses (or --map)");
  c.option("--marker", o->marker, "Log: marker detector file (dsmcl run --write-marker) for a bag's camera images");
  c.option("--topic", o->topics,
           "Log: a bag's topic of a role, role=NAME, as dsmcl replay takes it (camera=NAME repeatable: only those cameras)");
  c.option("--from-pairs", o->from_pairs, "CSV of pairs, header camera,x,y,z,u,v (world metres, pixels)");
  c.option("--image-size", o->image_size, "--from-pairs: WIDTHxHEIGHT of the cameras' images");
  c.option("--out", o->out, "Calibration YAML to write").required();
  c.option("--pose-source", o->pose_source, "Where the robot's position comes from: truth or estimate").show_default();
  c.option("--method", o->method,
           "Method whose camera is written: tsai, opencv, homography, or both (the lower held-out error of the two)")
      .show_default();
  c.option("--camera", o->cameras, "Scenario: a camera to calibrate (repeatable; default all)");
  c.option("--camera-size", o->camera_sizes,
           "Log: id=WIDTHxHEIGHT for each camera (repeatable; a bag's cameras: default their images' size)");
  c.option("--map", o->map, "Log with --pose-source estimate: map_server map YAML");
  c.option("--record-log", o->record_log, "Scenario: also write the drive as a CARMEN log (CAMDET lines)");
  c.option("--seed", o->seed, "Replace the scenario's seed");
  c.option("--set", o->sets, "Override a scenario key: key.path=value (repeatable)");
  c.option("--pairs", o->pairs, "Pairs per camera").show_default();
  c.option("--spacing", o->spacing, "Metres between kept pairs").show_default();
  c.option("--marker-height", o->marker_height, "Log: height of the marker plane, metres (a scenario knows its robot's)")
      .show_default();
  c.flag("--separate-fy", o->separate_fy, "Estimate fy apart from fx (non-square pixels; the principal point then held)");
  c.flag("--overwrite", o->overwrite, "Replace an existing calibration file");
  c.flag("--quiet", o->quiet, "No progress line");
  return c;
}

}  // namespace tools
