#include "scenarios/runner.h"

#include <algorithm>
#include <map>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>

#include "localizer_run.h"
#include "online_calibration.h"
#include "scenarios/camera_pipeline.h"
#include "scenarios/recorder.h"
#include "scenarios/run_profile.h"
#include "scenarios/snapshot.h"
#include "sim/logs/carmen_writer.h"
#include "sim/simulator.h"
#include "world/atomic_file.h"
#include "world/distance_field.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace scenarios {

void check_out_dir(const RunOptions& o) {
  if (o.out_dir.empty()) throw world::InputError("--out", 0, "", "expected a run folder");
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_directory(o.out_dir, ec))
    throw world::InputError(o.out_dir, 0, "", "expected a run folder, found a file");
  if (fs::exists(o.out_dir, ec) && !fs::is_empty(o.out_dir, ec)) {
    if (!o.overwrite)
      throw world::InputError(o.out_dir, 0, "", "run folder exists and is not empty (use --overwrite or another --out)");
    if (!fs::exists(fs::path(o.out_dir) / "summary.json"))
      throw world::InputError(o.out_dir, 0, "", "folder is not empty and is not a run folder: not overwriting it");
  }
}

namespace {

void prepare_out_dir(const RunOptions& o) {
  check_out_dir(o);
  if (!o.record_log.empty()) {
    if (fs::is_directory(o.record_log))
      throw world::InputError(o.record_log, 0, "", "expected a log file to write, found a folder");
    if (fs::exists(o.record_log) && !o.overwrite)
      throw world::InputError(o.record_log, 0, "", "file exists (use --overwrite or another name)");
  }
  std::error_code ec;
  if (fs::exists(o.out_dir, ec) && !fs::is_empty(o.out_dir, ec)) fs::remove_all(o.out_dir, ec);
}

// When to draw belief snapshots: the scenario's times, the run's, and every
// snapshot_interval, in seconds from the start.
class SnapshotSchedule {
 public:
  SnapshotSchedule(const Scenario& sc, const RunOptions& opt, double end_s) {
    times_ = sc.outputs.snapshot_times;
    times_.insert(times_.end(), opt.snapshot_times.begin(), opt.snapshot_times.end());
    if (sc.outputs.snapshot_interval_s > 0)
      for (double t = 0.0; t <= end_s + 1e-9; t += sc.outputs.snapshot_interval_s) times_.push_back(t);
    std::sort(times_.begin(), times_.end());
  }
  // True once for each scan at or after a due time (several due times: one snapshot).
  bool due(double rel) {
    if (next_ >= times_.size() || rel + 1e-9 < times_[next_]) return false;
    while (next_ < times_.size() && rel + 1e-9 >= times_[next_]) ++next_;
    return true;
  }

 private:
  std::vector<double> times_;
  std::size_t next_ = 0;
};

// Which camera frames go to frames/ (outputs.frames or RunOptions::write_frames):
// every one, or with RunOptions::frame_times only the frame each camera shows
// at each of those times (the last at or before it, while the next is not yet
// due: none while the camera is off). Times from the start, as snapshots'.
class FrameWriter {
 public:
  FrameWriter(const Scenario& sc, const RunOptions& opt)
      : on_(sc.outputs.frames || opt.write_frames), times_(opt.frame_times) {
    for (const auto& c : sc.cameras) period_s_[c.id] = 1.0 / c.rate_hz;
    if (on_) fs::create_directories(fs::path(opt.out_dir) / "frames");
  }
  void on_frame(const world::CameraFrame& frame, double stamp, double rel, const RunRecorder& rec) const {
    if (!on_ || !wanted(frame.camera_id, rel)) return;
    world::write_image_atomically(rec.frame_path(frame.camera_id, stamp), frame.image);
  }

 private:
  bool wanted(const std::string& camera, double rel) const {
    if (times_.empty()) return true;
    const auto period = period_s_.find(camera);
    const double next = period == period_s_.end() ? 0.0 : period->second;
    // Frame names hold 0.01 s: a frame named 12.00 may be from 11.995 s on.
    return std::any_of(times_.begin(), times_.end(),
                       [&](double t) { return rel <= t + 0.005 && t + 0.005 < rel + next; });
  }
  bool on_;
  std::vector<double> times_;
  std::map<std::string, double> period_s_;
};

// Detections of the last 2 s, for the snapshots.
class RecentDetections {
 public:
  void add(const world::Detection& d, double stamp) {
    recent_.push_back(d);
    drop_before(stamp - kSeconds);
  }
  // Those of the kSeconds before `stamp` (none once the cameras stopped seeing the robot).
  std::vector<world::Detection> list(double stamp) {
    drop_before(stamp - kSeconds);
    return {recent_.begin(), recent_.end()};
  }

 private:
  static constexpr double kSeconds = 2.0;
  void drop_before(double t) {
    while (!recent_.empty() && recent_.front().stamp < t) recent_.pop_front();
  }
  std::deque<world::Detection> recent_;
};

// What the cameras saw, to every localizer: a marker found (through the
// camera's model, a floor detection) or a frame without it (negative
// evidence), from a rendered frame, an analytic camera or a log's line.
// Also recorded: events.csv, the snapshots' recent detections and which
// cameras saw nothing last, and the recorded log's camera line.
class CameraInput {
 public:
  CameraInput(CameraPipeline* cameras, std::vector<LocalizerRun>& locs, RunRecorder& rec, sim::CarmenLogWriter* log,
              OnlineCalibration* online)
      : cameras_(cameras), locs_(locs), rec_(rec), log_(log), online_(online) {
    // Online calibration pairs come from the first localizer that weighs
    // camera detections (the one the cameras are for), else the first.
    for (std::size_t i = 0; i < locs.size(); ++i)
      if (locs[i].weighs_detections()) {
        calibrating_localizer_ = i;
        break;
      }
  }

  // Camera `camera` processed a frame captured at `capture`; it arrived at
  // `stamp` (`rel` seconds from the start).
  void on_frame(const std::string& camera, double capture, const std::optional<cameras::MarkerDetection>& marker,
                double stamp, double rel) {
    record_line(camera, capture, marker);
    if (!cameras_) return;
    if (marker && online_ && online_->collecting(camera)) {
      calibrate_online(camera, capture, marker->centre, stamp);
      return;  // an unknown camera: its frames are no evidence yet
    }
    if (marker) empty_.erase(camera);
    else empty_.insert(camera);
    if (marker) {
      flush();
      if (auto d = cameras_->to_detection(camera, *marker, capture)) on_detection(*d, stamp, rel);
    } else if (const auto* raster = cameras_->raster(camera)) {
      // Frames of several cameras captured at one stamp: one pass (flush).
      if (!empty_rasters_.empty() && empty_stamp_ != capture) flush();
      empty_rasters_.push_back(raster);
      empty_stamp_ = capture;
    }
  }
  // The empty frames held back to be weighed together: before any other
  // measurement, and at the end.
  void flush() {
    if (empty_rasters_.empty()) return;
    for (auto& l : locs_) l.on_empty_frames(empty_rasters_, empty_stamp_);
    empty_rasters_.clear();
  }
  // A floor detection with no camera model to go through (a source without cameras).
  void on_detection(const world::Detection& d, double stamp, double rel) {
    rec_.add_detection(d, stamp);
    recent_.add(d, stamp);
    const bool learned = cameras_ && cameras_->learned_model(d.camera_id);
    for (auto& l : locs_) l.on_detection(d, learned, rel);
  }
  std::vector<world::Detection> recent(double stamp) { return recent_.list(stamp); }
  const std::set<std::string>& empty_cameras() const { return empty_; }

 private:
  void calibrate_online(const std::string& camera, double capture, const Eigen::Vector2d& pixel, double stamp) {
    if (locs_.empty()) return;
    const auto outcome =
        online_->on_marker(camera, capture, pixel, locs_[calibrating_localizer_].filter().estimate());
    if (!outcome) return;
    if (outcome->calibration) cameras_->set_calibration(camera, *outcome->calibration);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    rec_.add_event({stamp, outcome->calibration ? "calibrated" : "calibration_failed", camera, nan, nan, outcome->message});
  }
  // What a camera's detector saw, as a log's camera line.
  void record_line(const std::string& camera, double at, const std::optional<cameras::MarkerDetection>& mk) {
    if (!log_) return;
    sim::PixelDetection p;
    p.stamp = at;
    p.camera_id = camera;
    p.detected = mk.has_value();
    if (mk) p.u = mk->centre.x(), p.v = mk->centre.y(), p.size_px = std::max(mk->size_px, 1.0), p.confidence = mk->confidence;
    log_->write_detection(p);
  }

  CameraPipeline* cameras_;
  std::vector<LocalizerRun>& locs_;
  RunRecorder& rec_;
  sim::CarmenLogWriter* log_;
  OnlineCalibration* online_;
  std::size_t calibrating_localizer_ = 0;
  std::vector<const localization::VisibilityRaster*> empty_rasters_;
  double empty_stamp_ = 0.0;
  RecentDetections recent_;
  std::set<std::string> empty_;  // cameras whose latest frame showed no robot
};

// Charges the wall time since its previous lap to one stage of the profile,
// so every second of the run lands in exactly one.
class StageClock {
 public:
  explicit StageClock(std::chrono::steady_clock::time_point start) : last_(start) {}
  void lap(double& stage) {
    const auto now = std::chrono::steady_clock::now();
    stage += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_;
};

void print_progress(double rel, double end_s, const std::vector<LocalizerRun>& locs, const RunRecorder& rec,
                    bool have_truth) {
  std::fprintf(stderr, "\r  t = %6.1f / %.1f s", rel, end_s);
  for (std::size_t i = 0; i < locs.size(); ++i) {
    const MetricsRow& last = rec.rows(i).back();
    // Without a reference pose (a bag), the scan's fit to the map instead of the error.
    if (have_truth)
      std::fprintf(stderr, "   %s: %.2f m, %zu particles", locs[i].name().c_str(), last.error_m, locs[i].filter().size());
    else
      std::fprintf(stderr, "   %s: %.0f%% of beams fit, %zu particles", locs[i].name().c_str(),
                   100.0 * last.beams_within_10cm, locs[i].filter().size());
  }
  std::fflush(stderr);
}

// The run loop: next measurement -> every localizer. `cameras` (may be null)
// turns frames into detections and supplies the cameras' views; `lines` (may
// be null) are a log's camera lines, merged in by stamp. `setup_s`: the
// caller's setup before (the simulator, the cameras' detector training).
RunResult run_stream(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     CameraPipeline* cameras, const std::vector<sim::PixelDetection>* lines, double setup_s) {
  prepare_out_dir(opt);
  const auto wall_start = std::chrono::steady_clock::now();
  RunProfile profile;
  profile.setup_s = setup_s;
  StageClock clock(wall_start);
  double localizers_s = 0.0;  // every call into the localizers: updates, then bookkeeping
  std::vector<LocalizerRun> locs;
  RunInfo info{sc.name, sc.file, sc.seed, source.description(), {}, 0.0};
  for (const auto& spec : sc.localizers) {
    locs.emplace_back(spec, sc);
    info.localizers.push_back(spec.name);
  }
  RunRecorder rec(opt.out_dir, info);
  const world::DistanceField fit_field(*sc.map, 1.0);
  const double end_s = opt.stop_at_s >= 0 ? opt.stop_at_s : sc.duration_s;
  SnapshotSchedule snapshots(sc, opt, end_s);
  const FrameWriter frames(sc, opt);

  std::optional<world::Pose2> truth;
  std::vector<Eigen::Vector2d> true_path;
  std::ostringstream log;
  std::optional<sim::CarmenLogWriter> recorder;
  if (!opt.record_log.empty()) recorder.emplace(log);
  std::optional<OnlineCalibration> online;
  if (cameras) online.emplace(sc);
  CameraInput camera_input(cameras, locs, rec, recorder ? &*recorder : nullptr, online ? &*online : nullptr);
  std::size_t next_line = 0;
  const auto feed_lines = [&](double before) {
    for (; lines && next_line < lines->size() && (*lines)[next_line].stamp < before; ++next_line) {
      const sim::PixelDetection& p = (*lines)[next_line];
      std::optional<cameras::MarkerDetection> marker;
      if (p.detected) marker = cameras::MarkerDetection{{p.u, p.v}, p.size_px, p.confidence};
      camera_input.on_frame(p.camera_id, p.stamp, marker, p.stamp, p.stamp - info.start_stamp);
    }
  };
  RunResult result;
  result.out_dir = opt.out_dir;
  result.localizers = info.localizers;
  double last_stamp = 0.0, next_progress = 0.0;
  bool first = true;
  const double rendered_before = cameras ? cameras->render_seconds() : 0.0;
  clock.lap(profile.setup_s);

  for (;;) {
    const std::optional<world::Measurement> m = source.next();
    clock.lap(profile.simulation_s);
    if (!m) break;
    if (opt.stop && opt.stop->load(std::memory_order_relaxed)) {
      result.interrupted = true;
      break;
    }
    const double stamp = world::stamp_of(*m);
    if (first) {
      info.start_stamp = stamp;
      rec.set_start_stamp(stamp);
      first = false;
    }
    // Snapshot, progress and stop times count from the first stamp (a log's are epoch seconds).
    const double rel = stamp - info.start_stamp;
    if (rel > end_s + 1e-9 && opt.stop_at_s >= 0) break;
    last_stamp = std::max(last_stamp, stamp);  // a late camera's frame carries its capture stamp
    // A log's camera lines of earlier stamps, after everything else of their
    // stamp (as the simulator's frames come after its odometry and scan).
    feed_lines(stamp);
    // Empty frames wait for the other cameras' frames of their stamp only.
    if (!std::holds_alternative<world::CameraFrame>(*m)) camera_input.flush();
    clock.lap(localizers_s);
    if (recorder) recorder->write(*m);
    clock.lap(profile.writing_s);
    if (auto* gt = std::get_if<world::GroundTruth>(&*m)) {
      truth = gt->pose;
    } else if (auto* od = std::get_if<world::OdometryReading>(&*m)) {
      for (auto& l : locs) l.on_odometry(*od);
      clock.lap(localizers_s);
    } else if (auto* ev = std::get_if<world::Event>(&*m)) {
      rec.add_event(*ev);
      if (cameras) cameras->on_event(*ev);
    } else if (auto* det = std::get_if<world::Detection>(&*m)) {
      // An analytic camera's pixel goes through the camera's model like a frame's.
      if (cameras) camera_input.on_frame(det->camera_id, det->stamp, cameras::MarkerDetection{det->pixel, 0.0, 1.0}, stamp, rel);
      else camera_input.on_detection(*det, stamp, rel);
    } else if (auto* fr = std::get_if<world::CameraFrame>(&*m)) {
      frames.on_frame(*fr, stamp, rel, rec);
      clock.lap(profile.writing_s);
      // A frame arrives only while its camera is on: without the robot, it is evidence too.
      if (cameras) {
        const std::optional<cameras::MarkerDetection> marker = cameras->find_marker(*fr);
        clock.lap(profile.detection_s);
        camera_input.on_frame(fr->camera_id, fr->stamp, marker, stamp, rel);
        clock.lap(localizers_s);
      }
    } else if (auto* scan = std::get_if<world::LaserScan>(&*m)) {
      ++result.laser_scans;
      if (truth) true_path.push_back(truth->translation());
      for (std::size_t i = 0; i < locs.size(); ++i) {
        const MetricsRow row = locs[i].on_scan(*scan, stamp, rel, truth, fit_field);
        clock.lap(localizers_s);
        rec.add_row(i, row);
        clock.lap(profile.writing_s);
      }
      if (snapshots.due(rel)) {
        SnapshotScene scene{rel, &sc, scan, truth, &true_path, camera_input.recent(stamp), {}, {}, camera_input.empty_cameras()};
        if (cameras) scene.cameras = cameras->views();
        for (const auto& v : scene.cameras)
          if (cameras->learned_model(v.id)) scene.learned_cameras.insert(v.id);
        for (const auto& l : locs)
          world::write_image_atomically(rec.snapshot_path(l.name(), rel),
                                        draw_snapshot(l.snapshot(scene), sc.outputs.pixels_per_metre));
        clock.lap(profile.writing_s);
      }
      if (opt.progress && rel >= next_progress) {
        print_progress(rel, end_s, locs, rec, truth.has_value());
        next_progress = rel + std::max(1.0, 0.05 * end_s);
      }
      clock.lap(profile.bookkeeping_s);
    }
  }
  feed_lines(std::nextafter(last_stamp, HUGE_VAL));  // those of the last stamp
  camera_input.flush();
  clock.lap(localizers_s);
  if (opt.progress) std::fprintf(stderr, "\n");
  result.sim_seconds = last_stamp - info.start_stamp;
  profile.rendering_s = cameras ? cameras->render_seconds() - rendered_before : 0.0;
  profile.simulation_s -= profile.rendering_s;  // the simulator renders the frames in next()
  for (const auto& l : locs) {
    profile.localizers.push_back(l.profile());
    // Their one-time work inside the updates (ray tables) counts as setup;
    // what they did besides updating (estimates, metrics rows) as bookkeeping.
    profile.setup_s += l.setup_seconds_in_updates();
    localizers_s -= l.setup_seconds_in_updates() + l.profile().update_s;
  }
  profile.bookkeeping_s += localizers_s;
  profile.total_s = profile.setup_s + profile.simulation_s + profile.rendering_s + profile.detection_s +
                    profile.bookkeeping_s + profile.writing_s;
  for (const auto& l : profile.localizers) profile.total_s += l.update_s;
  result.profile = profile;
  std::vector<LocalizerSummary> figures;
  for (const auto& l : locs) figures.push_back(l.figures());
  std::map<std::string, double> numbers = opt.summary_numbers;
  // From the first measurement's preparation on, without the caller's setup (the profile has it).
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  numbers["realtime_factor"] = result.sim_seconds / std::max(result.wall_seconds, 1e-9);
  rec.set_profile(profile, opt.profile_in_summary);
  result.summaries = rec.finish(result.sim_seconds, result.wall_seconds, numbers, figures, !result.interrupted);
  if (recorder && !result.interrupted) world::write_file_atomically(opt.record_log, log.str());
  // The cameras the run calibrated itself, as `dsmcl calibrate` writes them.
  if (online && !online->calibrated().cameras.empty())
    cameras::write_calibration_file((fs::path(opt.out_dir) / "calibration.yaml").string(), online->calibrated());
  return result;
}

}  // namespace

RunResult run_source(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     CameraPipeline* cameras, const std::vector<sim::PixelDetection>* camera_lines) {
  return run_stream(source, sc, opt, cameras, camera_lines, 0.0);
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  sim::Simulator simulator(sc.sim);
  // Built before the run (renderer, detector training: a few tenths of a second per camera).
  CameraPipeline cameras(sc);
  cameras.attach(simulator);
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run_stream(simulator, sc, opt, &cameras, nullptr, setup_s);
}

}  // namespace scenarios
