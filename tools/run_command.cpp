// `dsmcl run` and `dsmcl render`: load a scenario, run it headless, print a summary.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <sys/resource.h>

#include "cameras/camera_pipeline.h"
#include "commands.h"
#include "interrupt.h"
#include "scenarios/camera_wiring.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "world/input_error.h"

namespace tools {
namespace {

std::string default_out_dir(const scenarios::Scenario& s) {
  return "runs/" + s.name + "_seed" + std::to_string(s.seed);
}

scenarios::Scenario load(const std::string& file, const std::vector<std::string>& sets,
                         const std::optional<std::uint64_t>& seed, const std::string& calibration = "") {
  scenarios::LoadOptions lo;
  lo.overrides = sets;
  lo.seed = seed;
  lo.calibration_file = calibration;
  return scenarios::load_scenario(file, lo);
}

void print_summary(const scenarios::RunResult& r) {
  std::printf("%-20s %14s %14s %16s %14s\n", "localizer", "converged at", "final error", "RMSE after conv.",
              "mean particles");
  for (std::size_t i = 0; i < r.localizers.size(); ++i) {
    const auto& s = r.summaries[i];
    char conv[32] = "never", rmse[32] = "-";
    if (s.converged_at_s) std::snprintf(conv, sizeof conv, "%.1f s", *s.converged_at_s);
    if (s.rmse_after_convergence_m) std::snprintf(rmse, sizeof rmse, "%.3f m", *s.rmse_after_convergence_m);
    std::printf("%-20s %14s %12.3f m %16s %14.0f\n", r.localizers[i].c_str(), conv, s.final_error_m, rmse,
                s.mean_particles);
    for (const auto& k : s.recoveries) {
      if (k.recovered_at_s)
        std::printf("%-20s   kidnapped at %.1f s, recovered after %.1f s\n", "", k.kidnap_at_s,
                    *k.recovered_at_s - k.kidnap_at_s);
      else
        std::printf("%-20s   kidnapped at %.1f s, not recovered\n", "", k.kidnap_at_s);
    }
  }
  std::printf("%.1f simulated s in %.2f wall s: %.1f simulated seconds per wall second, %zu laser scans\n",
              r.sim_seconds, r.wall_seconds, r.sim_seconds / std::max(r.wall_seconds, 1e-9), r.laser_scans);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("peak memory (RSS): %.0f MB\n", usage.ru_maxrss / 1024.0);  // Linux: ru_maxrss in KiB
}

// --profile: wall seconds per stage, their share of the run, and the
// whole run's simulated seconds per wall second (setup included).
void print_profile(const scenarios::RunResult& r) {
  const scenarios::RunProfile& p = r.profile;
  const double total = std::max(p.total_s, 1e-9);
  auto line = [&](const std::string& stage, double s) {
    std::printf("  %-28s %9.3f s %6.1f%%\n", stage.c_str(), s, 100.0 * s / total);
  };
  std::printf("profile (wall seconds):\n");
  line("setup", p.setup_s);
  line("simulation", p.simulation_s);
  line("rendering", p.rendering_s);
  line("detection", p.detection_s);
  for (const auto& l : p.localizers) line("update " + l.name, l.update_s);
  line("bookkeeping", p.bookkeeping_s);
  line("writing", p.writing_s);
  line("total", p.total_s);
  for (const auto& l : p.localizers)
    if (l.setup_s > 0.0) std::printf("  (setup of %s: %.3f s)\n", l.name.c_str(), l.setup_s);
  std::printf("%.1f simulated seconds per wall second, setup included\n", r.sim_seconds / total);
}

// The frame files in `frames_dir` (none when it does not exist).
std::size_t count_frames(const std::string& frames_dir) {
  std::error_code ec;
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(frames_dir, ec)) n += e.path().extension() == ".png";
  return n;
}

// The run's marker detector, trained as the run trains it (the same
// rendered frames and seed, so the same table), for dsmcl replay --marker.
void write_marker(const scenarios::Scenario& s, const std::string& path, bool overwrite) {
  if (s.log) throw world::InputError("--write-marker", 0, path, "goes with a simulated scenario, not a log source");
  if (std::filesystem::is_directory(path)) throw world::InputError(path, 0, "", "expected a file to write, found a folder");
  if (std::filesystem::exists(path) && !overwrite)
    throw world::InputError(path, 0, "", "file exists (use --overwrite or another name)");
  const cameras::CameraPipeline pipeline(scenarios::camera_setup(s));
  if (!pipeline.detector())
    throw world::InputError("--write-marker", 0, path, "a scenario with a rendered camera (detector: rendered)");
  pipeline.detector()->save(path);
}

}  // namespace

int run_run_command(const RunCommandOptions& o) {
  const scenarios::Scenario s = load(o.scenario, o.sets, o.seed, o.calibration);
  scenarios::RunOptions ro;
  ro.out_dir = o.out_dir.empty() ? default_out_dir(s) : o.out_dir;
  ro.overwrite = o.overwrite;
  ro.write_frames = o.frames;
  ro.progress = !o.quiet;
  ro.record_log = o.record_log;
  ro.profile_in_summary = o.profile;
  if (!o.write_marker.empty()) write_marker(s, o.write_marker, o.overwrite);
  if (s.log)
    std::printf("dsmcl run: %s (seed %llu, the log %s, %zu localizers) -> %s\n", s.name.c_str(),
                static_cast<unsigned long long>(s.seed), s.log->log.c_str(), s.localizers.size(), ro.out_dir.c_str());
  else
    std::printf("dsmcl run: %s (seed %llu, %.0f s simulated, %zu localizers) -> %s\n", s.name.c_str(),
                static_cast<unsigned long long>(s.seed), s.duration_s, s.localizers.size(), ro.out_dir.c_str());
  std::fflush(stdout);
  ro.stop = install_interrupt_handlers();
  const scenarios::RunResult r = scenarios::run_scenario(s, ro);
  if (r.interrupted) return report_interrupted(r);
  print_summary(r);
  if (o.profile) print_profile(r);
  std::printf("run folder: %s (summary.json, metrics.csv, trajectory_*.tum, events.csv, snapshots/)\n",
              r.out_dir.c_str());
  if (!o.record_log.empty()) std::printf("log: %s\n", o.record_log.c_str());
  return 0;
}

int run_render_command(const RenderCommandOptions& o) {
  std::vector<double> times;
  std::stringstream ss(o.at);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double t = std::stod(item, &used);
      if (used != item.size() || !(t >= 0) || !std::isfinite(t)) throw std::invalid_argument(item);
      times.push_back(t);
    } catch (const std::logic_error&) {
      throw world::InputError("--at", 0, "", "expected times in seconds separated by commas, got '" + item + "'");
    }
  }
  if (times.empty()) throw world::InputError("--at", 0, "", "expected at least one time");
  const scenarios::Scenario s = load(o.scenario, o.sets, o.seed);
  scenarios::RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.overwrite = o.overwrite;
  ro.snapshot_times = times;
  ro.stop_at_s = *std::max_element(times.begin(), times.end()) + 1e-6;
  ro.write_frames = true;
  ro.frame_times = times;
  ro.progress = false;
  const scenarios::RunResult r = scenarios::run_scenario(s, ro);
  std::printf("dsmcl render: snapshots at %zu times in %s/snapshots/\n", times.size(), r.out_dir.c_str());
  if (!s.cameras.empty()) {
    std::printf("camera frames at those times: %zu in %s/frames/\n", count_frames(r.out_dir + "/frames"),
                r.out_dir.c_str());
  }
  return 0;
}

Command run_command() {
  auto o = std::make_shared<RunCommandOptions>();
  Command c("run", "Run a scenario headless and write its run folder", [o] { return run_run_command(*o); });
  c.example("dsmcl run scenarios/office_tracking.yaml --set duration=20 --out runs/tracking");
  c.option("scenario", o->scenario, "Scenario YAML").required();
  c.option("--out", o->out_dir, "Run folder (default runs/<name>_seed<seed>)");
  c.option("--seed", o->seed, "Replace the scenario's seed");
  c.option("--set", o->sets, "Override a scenario key: key.path=value (repeatable)");
  c.option("--calibration", o->calibration, "Calibration file (dsmcl calibrate) for every camera");
  c.option("--write-marker", o->write_marker,
           "Also write the cameras' marker detector (for dsmcl replay --marker on the run's images)");
  c.option("--record-log", o->record_log, "Also write the run as a CARMEN log (odometry, scans, reference poses, CAMDET/CAMNODET)");
  c.flag("--overwrite", o->overwrite, "Replace an existing run folder");
  c.flag("--frames", o->frames, "Write camera frames to frames/");
  c.flag("--quiet", o->quiet, "No progress line");
  c.flag("--profile", o->profile, "Print where the wall time went (per stage); also into summary.json");
  return c;
}

Command render_command() {
  auto o = std::make_shared<RenderCommandOptions>();
  Command c("render", "Write belief snapshots (and camera frames) at given times",
            [o] { return run_render_command(*o); });
  c.example("dsmcl render scenarios/office_cameras.yaml --at 12,30 --out render/office_cameras");
  c.option("scenario", o->scenario, "Scenario YAML").required();
  c.option("--at", o->at, "Times in seconds, comma separated: 5,10,30").required();
  c.option("--out", o->out_dir, "Output folder").required();
  c.option("--seed", o->seed, "Replace the scenario's seed");
  c.option("--set", o->sets, "Override a scenario key: key.path=value (repeatable)");
  c.flag("--overwrite", o->overwrite, "Replace an existing output folder");
  return c;
}

}  // namespace tools
