#include "scenarios/runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>

#include "cameras/online_calibration.h"
#include "run_consumers.h"
#include "scenarios/camera_wiring.h"
#include "sim/stream_loop.h"
#include "sim/simulator.h"
#include "world/atomic_file.h"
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

// Every robot runs every localizer: the first robot's, then the next's.
std::vector<LocalizerRun> make_localizers(const Scenario& sc) {
  std::vector<LocalizerRun> locs;
  for (std::size_t k = 0; k < sc.robots.size(); ++k)
    for (const auto& spec : sc.localizers) locs.emplace_back(spec, sc, k);
  return locs;
}

RunInfo make_run_info(const Scenario& sc, const sim::MeasurementSource& source,
                      const std::vector<LocalizerRun>& locs) {
  RunInfo info{sc.name, sc.file, sc.seed, source.description(), {}, 0.0, {}, {}, false};
  for (const auto& l : locs) {
    info.localizers.push_back(l.key());
    info.localizer_names.push_back(l.name());
    info.robots.push_back(sc.robots.at(l.robot()).id);
  }
  info.team = sc.team();
  return info;
}

// The scenario's cameras with `calibration: online` but those a calibration
// file calibrates (--calibration FILE wins).
cameras::OnlineCalibration online_calibration(const Scenario& sc) {
  std::set<std::string> calibrated;
  for (const auto& [id, calibration] : sc.calibrations) calibrated.insert(id);
  return cameras::OnlineCalibration(sc.cameras, calibrated, sc.geometry,
                                    sc.sim.robots[0].robot.description.marker_height(), sc.file);
}

// A run: the run loop with the run's consumers (run_consumers.h), then the
// run folder's closing files. `cameras` (may be null) turns the stream's
// camera observations into detections and supplies the cameras' views.
// `setup_s`: the caller's setup before (the simulator, the cameras'
// detector training). The profile's clock charges every second to one stage.
class Run {
 public:
  Run(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt, cameras::CameraPipeline* cameras,
      double setup_s)
      : source_(source),
        opt_(opt),
        cameras_(cameras),
        wall_start_(std::chrono::steady_clock::now()),
        clock_(wall_start_),
        locs_(make_localizers(sc)),
        info_(make_run_info(sc, source, locs_)),
        rec_(opt.out_dir, info_),
        end_s_(opt.stop_at_s >= 0 ? opt.stop_at_s : sc.duration_s),
        window_(rec_, info_, opt.stop_at_s),
        online_(cameras ? std::make_optional(online_calibration(sc)) : std::nullopt),
        team_(sc.team() ? std::make_optional<TeamInput>(sc, locs_, rec_, cameras) : std::nullopt),
        camera_input_(cameras, locs_, rec_, online_ ? &*online_ : nullptr, window_, clock_, localizers_s_,
                      team_ ? &*team_ : nullptr),
        frames_(sc, opt, window_, rec_, clock_, profile_),
        feed_({sc, opt, window_, locs_, rec_, camera_input_, cameras, team_ ? &*team_ : nullptr, clock_, profile_,
               localizers_s_},
              end_s_),
        rendered_before_(cameras ? cameras->render_seconds() : 0.0),
        detected_before_(cameras ? cameras->detection_seconds() : 0.0) {
    if (!opt.record_log.empty()) log_.emplace(clock_, profile_);
    profile_.setup_s = setup_s;
    result_.out_dir = opt.out_dir;
    result_.localizers = info_.localizers;
    clock_.lap(profile_.setup_s);
  }

  RunResult run() {
    std::vector<sim::StreamConsumer*> consumers{&window_};
    TeamScanBatch batch(feed_);
    if (team_) consumers.push_back(&batch);
    consumers.push_back(&camera_input_);
    if (log_) consumers.push_back(&*log_);
    consumers.push_back(&frames_);
    consumers.push_back(&feed_);
    const sim::StreamEnd end = sim::run_loop(source_, consumers, {opt_.stop, &clock_, &profile_.simulation_s});
    result_.interrupted = end == sim::StreamEnd::kInterrupted;
    feed_.update_held_scans(nullptr);
    camera_input_.flush();
    clock_.lap(localizers_s_);
    if (opt_.progress) std::fprintf(stderr, "\n");
    return finish();
  }

 private:
  // The profile's totals, summary.json and the other files of the run's end.
  RunResult finish() {
    result_.laser_scans = feed_.laser_scans();
    result_.sim_seconds = window_.last_stamp() - info_.start_stamp;
    // The source renders the frames and finds the markers in next().
    profile_.rendering_s = cameras_ ? cameras_->render_seconds() - rendered_before_ : 0.0;
    profile_.detection_s = cameras_ ? cameras_->detection_seconds() - detected_before_ : 0.0;
    profile_.simulation_s -= profile_.rendering_s + profile_.detection_s;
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
    if (log_ && !result_.interrupted) world::write_file_atomically(opt_.record_log, log_->text());
    // The cameras the run calibrated itself, as `dsmcl calibrate` writes them.
    if (online_ && !online_->calibrated().cameras.empty())
      cameras::write_calibration_file((fs::path(opt_.out_dir) / "calibration.yaml").string(), online_->calibrated());
    return result_;
  }

  sim::MeasurementSource& source_;
  const RunOptions& opt_;
  cameras::CameraPipeline* cameras_;
  const std::chrono::steady_clock::time_point wall_start_;
  RunProfile profile_;
  sim::StageClock clock_;
  double localizers_s_ = 0.0;  // every call into the localizers: updates, then bookkeeping
  std::vector<LocalizerRun> locs_;
  RunInfo info_;
  RunRecorder rec_;
  const double end_s_;
  RunWindow window_;
  std::optional<cameras::OnlineCalibration> online_;  // with cameras
  std::optional<TeamInput> team_;                     // a team's
  CameraInput camera_input_;
  std::optional<LogRecording> log_;          // with RunOptions::record_log
  FrameRecording frames_;
  LocalizerFeed feed_;
  const double rendered_before_, detected_before_;
  RunResult result_;
};

RunResult run_stream(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     cameras::CameraPipeline* cameras, double setup_s) {
  prepare_out_dir(opt);
  return Run(source, sc, opt, cameras, setup_s).run();
}

}  // namespace

RunResult run_source(sim::MeasurementSource& source, const Scenario& sc, const RunOptions& opt,
                     cameras::CameraPipeline* cameras) {
  return run_stream(source, sc, opt, cameras, 0.0);
}

RunResult run_log(const Scenario& sc, OpenedLog& log, const RunOptions& opt) {
  std::optional<cameras::CameraPipeline> cameras;
  if (log.calibration) cameras.emplace(*log.calibration, sc.map);
  RunOptions options = opt;
  for (const auto& [key, value] : log.counters) options.summary_numbers[key] = value;
  return run_stream(*log.source, sc, options, cameras ? &*cameras : nullptr, 0.0);
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& opt) {
  if (scenario.log) {
    check_out_dir(opt);  // before reading a log that may take seconds
    Scenario sc = scenario;
    OpenedLog log = open_log(sc);
    return run_log(sc, log, opt);
  }
  const Scenario& sc = scenario;
  const auto start = std::chrono::steady_clock::now();
  sim::Simulator simulator(sc.sim);
  // Built before the run (renderer, detector training: a few tenths of a second per camera).
  cameras::CameraPipeline cameras(camera_setup(sc));
  attach_cameras(cameras, simulator);
  MarkerFinding stream(simulator, cameras);
  const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run_stream(stream, sc, opt, &cameras, setup_s);
}

}  // namespace scenarios
