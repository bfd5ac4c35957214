#pragma once
// Writes the run folder (DESIGN.md "Run folder"; issue 4's contract):
// summary.json, metrics.csv, trajectory_<localizer>.tum, events.csv,
// snapshots/, each file through its writer in scenarios/run_folder (the
// schema; its readers read them back). Every stream is written under "<name>.partial" and renamed when
// the run finishes or is stopped (finish); metrics.csv.partial is flushed
// after every row, so a run killed outright leaves every row it had.
// summary.json says "complete": false from the start and is replaced
// atomically by finish; it holds no wall-clock figure (those are in
// timing.json), so the same scenario, seed and binary give the same bytes.

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "run_folder/events_csv.h"
#include "run_folder/metrics_csv.h"
#include "scenarios/metrics.h"
#include "scenarios/run_profile.h"
#include "world/measurements.h"

namespace scenarios {

struct RunInfo {
  std::string scenario;     // its name
  std::string scenario_file;
  std::uint64_t seed = 0;
  std::string source;       // MeasurementSource::description()
  // One entry per (robot, localizer) the run keeps: its key (what names its
  // files and summary entry: the localizer's name, in a team
  // "<robot>_<localizer>"), the localizer's name and the robot's id.
  std::vector<std::string> localizers;
  double start_stamp = 0.0;  // summary times are counted from here (0 in simulation; a log's first stamp)
  std::vector<std::string> localizer_names;  // metrics.csv `localizer` (empty: the keys)
  std::vector<std::string> robots;           // metrics.csv `robot` (empty: "robot" for every one)
  bool team = false;                         // more than one robot: summary.json has a robots section
};

class RunRecorder {
 public:
  // Creates `out_dir` (and snapshots/); throws std::runtime_error naming the path on failure.
  RunRecorder(std::string out_dir, RunInfo info);
  ~RunRecorder();
  RunRecorder(const RunRecorder&) = delete;
  RunRecorder& operator=(const RunRecorder&) = delete;

  const std::string& out_dir() const { return out_dir_; }
  std::string snapshot_path(const std::string& localizer, double t) const;
  std::string frame_path(const std::string& camera, double t) const;

  void set_start_stamp(double stamp) { info_.start_stamp = stamp; }
  void add_row(std::size_t localizer, const MetricsRow& row);
  void add_event(const world::Event& event);
  void add_detection(const world::Detection& detection, double t);

  const std::vector<MetricsRow>& rows(std::size_t localizer) const { return rows_.at(localizer); }
  const std::vector<double>& kidnaps() const { return kidnaps_; }

  // Summaries from the rows, renames the streams into place, writes summary.json
  // ("complete": `complete`; false for a run stopped early by a signal).
  // `runner_figures` (one per localizer, may be empty) carries the runner's
  // ms_per_update, ns_per_particle_beam and beams_within_10cm into the summaries.
  // Where the run's time went, for finish to write into timing.json (and
  // into summary.json too with `in_summary`).
  void set_profile(const RunProfile& profile, bool in_summary) {
    profile_ = profile;
    profile_in_summary_ = in_summary;
  }
  std::vector<LocalizerSummary> finish(double sim_seconds, double wall_seconds,
                                       const std::map<std::string, double>& extra_numbers = {},
                                       const std::vector<LocalizerSummary>& runner_figures = {}, bool complete = true);

 private:
  void write_summary(bool complete, double sim_seconds, const std::vector<LocalizerSummary>& s,
                     const std::map<std::string, double>& extra);
  void write_timing(double wall_seconds, const std::vector<LocalizerSummary>& s,
                    const std::map<std::string, double>& extra);
  std::string out_dir_;
  RunInfo info_;
  std::optional<run_folder::MetricsCsvWriter> metrics_;
  std::optional<run_folder::EventsCsvWriter> events_;
  std::vector<std::unique_ptr<std::ofstream>> trajectories_;
  std::vector<std::vector<MetricsRow>> rows_;
  std::vector<double> kidnaps_;
  std::map<std::string, int> event_counts_;
  bool finished_ = false;
  std::optional<RunProfile> profile_;
  bool profile_in_summary_ = false;
};

}  // namespace scenarios
