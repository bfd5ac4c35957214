#pragma once
// summary.json: what a run gave, the same bytes for the same scenario, seed
// and binary (no wall-clock figure unless asked for: timing.json has them).
//   {"scenario", "scenario_file", "seed", "source", "version", "sim_seconds",
//    "complete", "events": {kind: count}, <extra numbers>...,
//    "localizers": {name: {converged_at_s, ..., "recoveries": [...]}},
//    "profile" (dsmcl run --profile only)}
// Numbers "%.6f", null for none (or a NaN); counts as integers. Written
// whole to a temporary name and renamed (world/atomic_file.h): a reader sees
// the old file or the new, never half of one.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "run_folder/profile.h"

namespace run_folder {

// converged_at_s (and a recovery's recovered_at_s): the first metrics row
// from which the position error stays below this, to the end of the run or
// to the next kidnap (scenarios/metrics.h summarize).
inline constexpr double kConvergedBelowM = 0.3;

struct Recovery {
  double kidnap_at_s = 0.0;
  std::optional<double> recovered_at_s;  // time (from the start) it converged again
};

// One localizer's figures (scenarios/metrics.h summarize fills the first
// group from the metrics rows; the runner the rest).
struct LocalizerSummary {
  std::optional<double> converged_at_s;
  double final_error_m = 0.0;
  std::optional<double> rmse_after_convergence_m;
  std::optional<double> heading_rmse_after_convergence_deg;
  double mean_particles = 0.0;
  std::vector<Recovery> recoveries;  // one per kidnap
  // Filled by the runner (not by summarize): cost of the filter and the
  // reference-free fit of the scans to the map.
  std::optional<double> ms_per_update;         // wall ms per filter update (motion + sensor + resampling)
  std::optional<double> ns_per_particle_beam;  // wall ns per particle per beam used
  // Share of valid beams ending within 0.1 m of an occupied cell, cast from the
  // estimate at each scan (a fit that needs no reference pose; see FitFigures).
  std::optional<double> beams_within_10cm;            // mean over the scans from confident_from_s on
  std::optional<double> beams_within_10cm_whole_run;  // mean over every scan
  std::optional<double> confident_from_s;             // reference-free convergence time
  // Camera observations the filter weighed (camera_detections).
  std::size_t detections_applied = 0;       // positive: a camera saw the robot
  std::size_t negative_frames_applied = 0;  // negative: a camera that is on saw nothing
  std::optional<double> first_detection_s;  // seconds from the start, of the first one applied
  std::size_t detection_resets = 0;         // detections the belief could not explain: sensor resetting
};

struct SummaryLocalizer {
  std::string name;
  LocalizerSummary figures;
  // Each recovery's recovery_time_s as the file has it (recovered_at_s -
  // kidnap_at_s, worked out before both were rounded to 6 decimals; null:
  // never recovered). Filled by read_summary_json; the writer works it out
  // from figures.recoveries and ignores this.
  std::vector<std::optional<double>> recovery_times_s;
};

// A team's robot and its localizers' figures (under the localizers' own names).
struct SummaryRobot {
  std::string id;
  std::vector<SummaryLocalizer> localizers;
};

struct Summary {
  std::string scenario;       // its name
  std::string scenario_file;
  std::uint64_t seed = 0;
  std::string source;         // the measurement source's one-line description
  std::string version;        // dsmcl's
  double sim_seconds = 0.0;   // seconds of the run (simulated, or of the log)
  bool complete = false;      // false while running and for a run stopped early
  std::map<std::string, int> events;                // events.csv rows by kind
  std::map<std::string, double> extra_numbers;      // other figures (a log player's counters), top-level keys
  std::vector<SummaryLocalizer> localizers;         // in the scenario's order (a team's: "<robot>_<localizer>")
  std::vector<SummaryRobot> robots;                 // a team's, in its order; empty for one robot (no section)
  std::optional<RunProfile> profile;                // only when asked for: then the bytes differ from run to run

  // The localizer of that name, or nullptr.
  const SummaryLocalizer* localizer(const std::string& name) const;
};

// The file's text.
std::string summary_json(const Summary& summary);
// Writes it to `path` atomically; throws std::runtime_error naming the path.
void write_summary_json(const std::string& path, const Summary& summary);

// Reads summary.json. scenario, seed, complete and localizers are required;
// any other key may be absent (an optional figure: nullopt, final_error_m
// and mean_particles: NaN, a count: 0, a string: empty). A top-level key
// the schema does not name is an extra number (null: NaN). Throws
// world::InputError naming the file, the line and the key (a dotted path,
// "localizers.kld.converged_at_s") and what was expected.
Summary read_summary_json(const std::string& path);

// True when `path` is a readable JSON object whose "complete" is true; false
// for a missing, unreadable or unfinished one (never throws).
bool summary_complete(const std::string& path);

}  // namespace run_folder
