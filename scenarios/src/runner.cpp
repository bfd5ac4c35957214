#include "scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "localizer_run.h"
#include "scenarios/camera_pipeline.h"
#include "scenarios/recorder.h"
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

// Detections of the last 2 s, for the snapshots.
class RecentDetections {
 public:
  void add(const world::Detection& d, double stamp) {
    recent_.push_back(d);
    while (!recent_.empty() && recent_.front().stamp < stamp - 2.0) recent_.pop_front();
  }
  std::vector<world::Detection> list() const { return {recent_.begin(), recent_.end()}; }

 private:
  std::deque<world::Detection> recent_;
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
// turns frames into detections and supplies the cameras' views.
RunResult run_stream(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     CameraPipeline* cameras) {
  prepare_out_dir(opt);
  const auto wall_start = std::chrono::steady_clock::now();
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
  const bool frames = sc.outputs.frames || opt.write_frames;
  if (frames) fs::create_directories(fs::path(opt.out_dir) / "frames");

  std::optional<world::Pose2> truth;
  std::vector<Eigen::Vector2d> true_path;
  RecentDetections recent;
  std::set<std::string> empty_cameras;  // cameras whose latest frame showed no robot
  std::ostringstream log;
  std::optional<sim::CarmenLogWriter> recorder;
  if (!opt.record_log.empty()) recorder.emplace(log);
  // What a camera's detector saw, as a log's camera line.
  const auto record_pixel = [&](const std::string& camera, double at, const std::optional<cameras::MarkerDetection>& mk) {
    if (!recorder) return;
    sim::PixelDetection p;
    p.stamp = at;
    p.camera_id = camera;
    p.detected = mk.has_value();
    if (mk) p.u = mk->centre.x(), p.v = mk->centre.y(), p.size_px = std::max(mk->size_px, 1.0), p.confidence = mk->confidence;
    recorder->write_detection(p);
  };
  auto record_detection = [&](const world::Detection& d, double stamp) {
    rec.add_detection(d, stamp);
    recent.add(d, stamp);
  };
  RunResult result;
  result.out_dir = opt.out_dir;
  result.localizers = info.localizers;
  double last_stamp = 0.0, next_progress = 0.0;
  bool first = true;

  while (auto m = source.next()) {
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
    last_stamp = stamp;
    if (recorder) recorder->write(*m);
    if (auto* gt = std::get_if<world::GroundTruth>(&*m)) {
      truth = gt->pose;
    } else if (auto* od = std::get_if<world::OdometryReading>(&*m)) {
      for (auto& l : locs) l.on_odometry(*od);
    } else if (auto* ev = std::get_if<world::Event>(&*m)) {
      rec.add_event(*ev);
      if (cameras) cameras->on_event(*ev);
    } else if (auto* det = std::get_if<world::Detection>(&*m)) {
      // An analytic camera's pixel goes through the camera's model like a frame's.
      record_pixel(det->camera_id, det->stamp, cameras::MarkerDetection{det->pixel, 0.0, 1.0});
      const auto d = cameras ? cameras->to_detection(det->camera_id, {det->pixel, 0.0, 1.0}, det->stamp) : *det;
      if (d) {
        record_detection(*d, stamp);
        const bool learned = cameras && cameras->learned_model(d->camera_id);
        for (auto& l : locs) l.on_detection(*d, learned, rel);
      }
    } else if (auto* fr = std::get_if<world::CameraFrame>(&*m)) {
      if (frames) world::write_image_atomically(rec.frame_path(fr->camera_id, stamp), fr->image);
      if (!cameras) continue;
      // A frame arrives only while its camera is on: without the robot, it is evidence too.
      const auto marker = cameras->find_marker(*fr);
      record_pixel(fr->camera_id, fr->stamp, marker);
      if (marker) empty_cameras.erase(fr->camera_id);
      else empty_cameras.insert(fr->camera_id);
      if (marker) {
        if (auto d = cameras->to_detection(fr->camera_id, *marker, fr->stamp)) {
          record_detection(*d, stamp);
          for (auto& l : locs) l.on_detection(*d, cameras->learned_model(fr->camera_id), rel);
        }
      } else if (const auto* raster = cameras->raster(fr->camera_id)) {
        for (auto& l : locs) l.on_empty_frame(*raster, fr->stamp);
      }
    } else if (auto* scan = std::get_if<world::LaserScan>(&*m)) {
      ++result.laser_scans;
      if (truth) true_path.push_back(truth->translation());
      for (std::size_t i = 0; i < locs.size(); ++i) rec.add_row(i, locs[i].on_scan(*scan, stamp, rel, truth, fit_field));
      if (snapshots.due(rel)) {
        SnapshotScene scene{rel, &sc, scan, truth, &true_path, recent.list(), {}, {}, empty_cameras};
        if (cameras) scene.cameras = cameras->views();
        for (const auto& v : scene.cameras)
          if (cameras->learned_model(v.id)) scene.learned_cameras.insert(v.id);
        for (const auto& l : locs)
          world::write_image_atomically(rec.snapshot_path(l.name(), rel),
                                        draw_snapshot(l.snapshot(scene), sc.outputs.pixels_per_metre));
      }
      if (opt.progress && rel >= next_progress) {
        print_progress(rel, end_s, locs, rec, truth.has_value());
        next_progress = rel + std::max(1.0, 0.05 * end_s);
      }
    }
  }
  if (opt.progress) std::fprintf(stderr, "\n");
  result.sim_seconds = last_stamp - info.start_stamp;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::vector<LocalizerSummary> figures;
  for (const auto& l : locs) figures.push_back(l.figures());
  std::map<std::string, double> numbers = opt.summary_numbers;
  numbers["realtime_factor"] = result.sim_seconds / std::max(result.wall_seconds, 1e-9);
  result.summaries = rec.finish(result.sim_seconds, result.wall_seconds, numbers, figures, !result.interrupted);
  if (recorder && !result.interrupted) world::write_file_atomically(opt.record_log, log.str());
  return result;
}

}  // namespace

RunResult run_source(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt) {
  return run_stream(source, sc, opt, nullptr);
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  sim::Simulator simulator(sc.sim);
  // Built before the run (renderer, detector training: a few tenths of a second per camera).
  CameraPipeline cameras(sc);
  cameras.attach(simulator);
  return run_stream(simulator, sc, opt, &cameras);
}

}  // namespace scenarios
