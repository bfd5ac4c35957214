#pragma once
// Runs a scenario: the simulator's measurement stream fed to every localizer
// side by side (the identical stream), recorded into a run folder.

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/metrics.h"
#include "scenarios/run_profile.h"
#include "scenarios/scenario.h"
#include "sim/source.h"

namespace cameras {
class CameraPipeline;
}

namespace scenarios {

struct RunOptions {
  std::string out_dir;
  bool overwrite = false;              // replace an existing run folder
  std::vector<double> snapshot_times;  // besides the scenario's own
  double stop_at_s = -1.0;             // < 0: the scenario's duration
  bool write_frames = false;           // besides outputs.frames
  // Frames written: with times here, only the frame each camera shows at
  // each (seconds from the start; `dsmcl render --at`); empty: every frame.
  std::vector<double> frame_times;
  bool progress = true;                // a progress line on stderr
  std::map<std::string, double> summary_numbers;  // added to summary.json (a log player's counters)
  // Also write the run's stream as a CARMEN log (sim::CarmenLogWriter: odometry,
  // scans, reference poses, a CAMDET or CAMNODET line per camera observation),
  // written atomically when the run ends. Empty: none.
  std::string record_log;
  // Polled once per measurement: when it turns true the run stops there and
  // its folder is closed with "complete": false (tools/interrupt.h sets it on
  // SIGINT / SIGTERM). The record_log is then not written. Null: never.
  const std::atomic<bool>* stop = nullptr;
  // Also write the profile (RunResult::profile) into summary.json, which
  // then differs from run to run; timing.json always has it.
  bool profile_in_summary = false;
};

struct RunResult {
  std::string out_dir;
  std::vector<std::string> localizers;
  std::vector<LocalizerSummary> summaries;
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  std::size_t laser_scans = 0;
  bool interrupted = false;  // stopped by RunOptions::stop before the end
  RunProfile profile;        // where the wall time went, setup included
};

// Throws world::InputError when the run folder exists and is not empty (and
// overwrite is off), or record_log exists (and overwrite is off), before
// anything is written. The source is the scenario's: the simulator, or its
// log (opened here; see run_log).
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

// A scenario over a log, its log opened by open_log (so a caller can show
// what it found first): the log's player through the same loop, the log's
// camera lines through the calibration file's cameras, and the player's
// counters in summary.json.
RunResult run_log(const Scenario& scenario, OpenedLog& log, const RunOptions& options);

// The checks the runs make on options.out_dir before writing, without
// touching it: none given, or a non-empty folder without --overwrite or that
// is not a run folder, throws world::InputError. For callers with slow work
// to do first (loading a long log), so the error comes before it.
void check_out_dir(const RunOptions& options);

// The same loop on any source (for tests that bring their own): the map and
// localizers come from the scenario. The stream's camera observations go
// through `cameras` to the localizers that weigh camera detections; null:
// they are ignored.
RunResult run_source(sim::MeasurementSource& source, const Scenario& scenario, const RunOptions& options,
                     cameras::CameraPipeline* cameras = nullptr);

}  // namespace scenarios
