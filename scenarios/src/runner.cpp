#include "scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include "camera_input.h"
#include "localizer_run.h"
#include "online_calibration.h"
#include "run_outputs.h"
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

std::vector<LocalizerRun> make_localizers(const Scenario& sc) {
  std::vector<LocalizerRun> locs;
  for (const auto& spec : sc.localizers) locs.emplace_back(spec, sc);
  return locs;
}

RunInfo make_run_info(const Scenario& sc, const sim::MeasurementSource& source) {
  RunInfo info{sc.name, sc.file, sc.seed, source.description(), {}, 0.0};
  for (const auto& spec : sc.localizers) info.localizers.push_back(spec.name);
  return info;
}

// The run loop: next measurement -> every localizer. `cameras` (may be null)
// turns frames into detections and supplies the cameras' views; `lines` (may
// be null) are a log's camera lines, merged in by stamp. `setup_s`: the
// caller's setup before (the simulator, the cameras' detector training).
// Each kind of measurement has its own step; the profile's clock charges
// every second to one stage.
class RunLoop {
 public:
  RunLoop(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt, CameraPipeline* cameras,
          const std::vector<sim::PixelDetection>* lines, double setup_s)
      : source_(source),
        sc_(sc),
        opt_(opt),
        cameras_(cameras),
        lines_(lines),
        wall_start_(std::chrono::steady_clock::now()),
        clock_(wall_start_),
        locs_(make_localizers(sc)),
        info_(make_run_info(sc, source)),
        rec_(opt.out_dir, info_),
        fit_field_(*sc.map, 1.0),
        end_s_(opt.stop_at_s >= 0 ? opt.stop_at_s : sc.duration_s),
        snapshots_(sc, opt, end_s_),
        painter_(sc.outputs.pixels_per_metre),
        frames_(sc, opt),
        camera_input_(cameras, locs_, rec_, start_log_recorder(), start_online_calibration()),
        rendered_before_(cameras ? cameras->render_seconds() : 0.0) {
    profile_.setup_s = setup_s;
    result_.out_dir = opt.out_dir;
    result_.localizers = info_.localizers;
    clock_.lap(profile_.setup_s);
  }

  RunResult run() {
    for (;;) {
      const std::optional<world::Measurement> m = source_.next();
      clock_.lap(profile_.simulation_s);
      if (!m) break;
      if (opt_.stop && opt_.stop->load(std::memory_order_relaxed)) {
        result_.interrupted = true;
        break;
      }
      if (!step(*m)) break;
    }
    feed_lines(std::nextafter(last_stamp_, HUGE_VAL));  // those of the last stamp
    camera_input_.flush();
    clock_.lap(localizers_s_);
    if (opt_.progress) std::fprintf(stderr, "\n");
    return finish();
  }

 private:
  sim::CarmenLogWriter* start_log_recorder() {
    if (!opt_.record_log.empty()) log_writer_.emplace(log_);
    return log_writer_ ? &*log_writer_ : nullptr;
  }
  OnlineCalibration* start_online_calibration() {
    if (cameras_) online_.emplace(sc_);
    return online_ ? &*online_ : nullptr;
  }

  // One measurement to the localizers; false: past the stop time.
  bool step(const world::Measurement& m) {
    const double stamp = world::stamp_of(m);
    if (first_) {
      info_.start_stamp = stamp;
      rec_.set_start_stamp(stamp);
      first_ = false;
    }
    // Snapshot, progress and stop times count from the first stamp (a log's are epoch seconds).
    const double rel = stamp - info_.start_stamp;
    if (rel > end_s_ + 1e-9 && opt_.stop_at_s >= 0) return false;
    last_stamp_ = std::max(last_stamp_, stamp);  // a late camera's frame carries its capture stamp
    // A log's camera lines of earlier stamps, after everything else of their
    // stamp (as the simulator's frames come after its odometry and scan).
    bool worked = feed_lines(stamp);
    // Empty frames wait for the other cameras' frames of their stamp only.
    if (!std::holds_alternative<world::CameraFrame>(m)) worked = camera_input_.flush() || worked;
    // Laps only after work (a clock read is 20 ns, and a simulation sends
    // some 200 measurements a second).
    if (worked) clock_.lap(localizers_s_);
    if (log_writer_) {
      log_writer_->write(m);
      clock_.lap(profile_.writing_s);
    }
    if (auto* gt = std::get_if<world::GroundTruth>(&m)) {
      truth_ = gt->pose;
    } else if (auto* od = std::get_if<world::OdometryReading>(&m)) {
      for (auto& l : locs_) l.on_odometry(*od);
      clock_.lap(localizers_s_);
    } else if (auto* ev = std::get_if<world::Event>(&m)) {
      rec_.add_event(*ev);
      if (cameras_) cameras_->on_event(*ev);
    } else if (auto* det = std::get_if<world::Detection>(&m)) {
      // An analytic camera's pixel goes through the camera's model like a frame's.
      if (cameras_)
        camera_input_.on_frame(det->camera_id, det->stamp, cameras::MarkerDetection{det->pixel, 0.0, 1.0}, stamp, rel);
      else
        camera_input_.on_detection(*det, stamp, rel);
    } else if (auto* fr = std::get_if<world::CameraFrame>(&m)) {
      on_frame(*fr, stamp, rel);
    } else if (auto* scan = std::get_if<world::LaserScan>(&m)) {
      on_scan(*scan, stamp, rel);
    }
    return true;
  }

  // A frame arrives only while its camera is on: without the robot, it is evidence too.
  void on_frame(const world::CameraFrame& fr, double stamp, double rel) {
    frames_.on_frame(fr, stamp, rel, rec_);
    clock_.lap(profile_.writing_s);
    if (!cameras_) return;
    const std::optional<cameras::MarkerDetection> marker = cameras_->find_marker(fr);
    clock_.lap(profile_.detection_s);
    camera_input_.on_frame(fr.camera_id, fr.stamp, marker, stamp, rel);
    clock_.lap(localizers_s_);
  }

  void on_scan(const world::LaserScan& scan, double stamp, double rel) {
    ++result_.laser_scans;
    if (truth_) true_path_.push_back(truth_->translation());
    for (std::size_t i = 0; i < locs_.size(); ++i) {
      const MetricsRow row = locs_[i].on_scan(scan, stamp, rel, truth_, fit_field_);
      clock_.lap(localizers_s_);
      rec_.add_row(i, row);
      clock_.lap(profile_.writing_s);
    }
    if (snapshots_.due(rel)) {
      write_snapshots(scan, stamp, rel);
      clock_.lap(profile_.writing_s);
    }
    if (opt_.progress && rel >= next_progress_) {
      print_progress(rel, end_s_, locs_, rec_, truth_.has_value());
      next_progress_ = rel + std::max(1.0, 0.05 * end_s_);
    }
    clock_.lap(profile_.bookkeeping_s);
  }

  void write_snapshots(const world::LaserScan& scan, double stamp, double rel) {
    SnapshotScene scene{rel, &sc_, &scan, truth_, &true_path_, camera_input_.recent(stamp), {}, {},
                        camera_input_.empty_cameras()};
    if (cameras_) scene.cameras = cameras_->views();
    for (const auto& v : scene.cameras)
      if (cameras_->learned_model(v.id)) scene.learned_cameras.insert(v.id);
    for (const auto& l : locs_)
      world::write_image_atomically(rec_.snapshot_path(l.name(), rel),
                                    painter_.draw(l.snapshot(scene)));
  }

  // A log's camera lines stamped before `before`, as frames' detector output.
  // false: there were none.
  bool feed_lines(double before) {
    const std::size_t first = next_line_;
    for (; lines_ && next_line_ < lines_->size() && (*lines_)[next_line_].stamp < before; ++next_line_) {
      const sim::PixelDetection& p = (*lines_)[next_line_];
      std::optional<cameras::MarkerDetection> marker;
      if (p.detected) marker = cameras::MarkerDetection{{p.u, p.v}, p.size_px, p.confidence};
      camera_input_.on_frame(p.camera_id, p.stamp, marker, p.stamp, p.stamp - info_.start_stamp);
    }
    return next_line_ != first;
  }

  // The profile's totals, summary.json and the other files of the run's end.
  RunResult finish() {
    result_.sim_seconds = last_stamp_ - info_.start_stamp;
    profile_.rendering_s = cameras_ ? cameras_->render_seconds() - rendered_before_ : 0.0;
    profile_.simulation_s -= profile_.rendering_s;  // the simulator renders the frames in next()
    for (const auto& l : locs_) {
      profile_.localizers.push_back(l.profile());
      // Their one-time work inside the updates (ray tables) counts as setup;
      // what they did besides updating (estimates, metrics rows) as bookkeeping.
      profile_.setup_s += l.setup_seconds_in_updates();
      localizers_s_ -= l.setup_seconds_in_updates() + l.profile().update_s;
    }
    profile_.bookkeeping_s += localizers_s_;
    profile_.total_s = profile_.setup_s + profile_.simulation_s + profile_.rendering_s + profile_.detection_s +
                       profile_.bookkeeping_s + profile_.writing_s;
    for (const auto& l : profile_.localizers) profile_.total_s += l.update_s;
    result_.profile = profile_;
    std::vector<LocalizerSummary> figures;
    for (const auto& l : locs_) figures.push_back(l.figures());
    std::map<std::string, double> numbers = opt_.summary_numbers;
    // From the first measurement's preparation on, without the caller's setup (the profile has it).
    result_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    numbers["realtime_factor"] = result_.sim_seconds / std::max(result_.wall_seconds, 1e-9);
    rec_.set_profile(profile_, opt_.profile_in_summary);
    result_.summaries = rec_.finish(result_.sim_seconds, result_.wall_seconds, numbers, figures, !result_.interrupted);
    if (log_writer_ && !result_.interrupted) world::write_file_atomically(opt_.record_log, log_.str());
    // The cameras the run calibrated itself, as `dsmcl calibrate` writes them.
    if (online_ && !online_->calibrated().cameras.empty())
      cameras::write_calibration_file((fs::path(opt_.out_dir) / "calibration.yaml").string(), online_->calibrated());
    return result_;
  }

  sim::MeasurementSource& source_;
  const Scenario& sc_;
  const RunOptions& opt_;
  CameraPipeline* cameras_;
  const std::vector<sim::PixelDetection>* lines_;
  const std::chrono::steady_clock::time_point wall_start_;
  RunProfile profile_;
  StageClock clock_;
  double localizers_s_ = 0.0;  // every call into the localizers: updates, then bookkeeping
  std::vector<LocalizerRun> locs_;
  RunInfo info_;
  RunRecorder rec_;
  const world::DistanceField fit_field_;
  const double end_s_;
  SnapshotSchedule snapshots_;
  SnapshotPainter painter_;
  const FrameWriter frames_;
  std::ostringstream log_;                         // the recorded CARMEN log, written at the end
  std::optional<sim::CarmenLogWriter> log_writer_;  // with RunOptions::record_log
  std::optional<OnlineCalibration> online_;        // with cameras
  CameraInput camera_input_;
  const double rendered_before_;
  std::optional<world::Pose2> truth_;
  std::vector<Eigen::Vector2d> true_path_;
  RunResult result_;
  std::size_t next_line_ = 0;
  double last_stamp_ = 0.0, next_progress_ = 0.0;
  bool first_ = true;
};

RunResult run_stream(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     CameraPipeline* cameras, const std::vector<sim::PixelDetection>* lines, double setup_s) {
  prepare_out_dir(opt);
  return RunLoop(source, sc, opt, cameras, lines, setup_s).run();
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
