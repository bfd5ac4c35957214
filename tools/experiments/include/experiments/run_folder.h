#pragma once
// Run folders read back for the tables and figures (summary.json and
// metrics.csv, through the schema's readers in scenarios/run_folder), and
// finding them: a sweep folder's sweep.json names its runs and their
// conditions; a plain run folder is one run of no condition.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace experiments {

// The per-localizer figures of summary.json that the tables use.
struct LocalizerFigures {
  std::optional<double> converged_at_s;            // null: never converged
  std::optional<double> rmse_after_convergence_m;  // null: never converged
  double final_error_m = 0.0;
  double mean_particles = 0.0;
  std::vector<std::optional<double>> recovery_times_s;  // one per kidnap; null: never recovered
};

// One localizer's time series from metrics.csv, one entry per laser scan.
struct Series {
  std::vector<double> t;             // seconds from the start of the run
  std::vector<double> error_m;       // position error of the estimate
  std::vector<double> sample_error_m;  // mean distance of all samples from the truth (the paper's error)
  std::vector<double> particles;
};

struct RunData {
  std::string folder;
  std::string scenario;
  std::uint64_t seed = 0;
  bool complete = false;
  std::vector<std::string> localizers;  // in summary.json order
  std::map<std::string, LocalizerFigures> figures;
  std::map<std::string, Series> series;  // filled by read_run_folder with metrics
};

// True when `folder`/summary.json exists and says "complete": true; false for
// a missing, unreadable or unfinished one (never throws).
bool run_complete(const std::string& folder);

// Reads summary.json and (with_metrics) metrics.csv. Throws
// world::InputError naming the file (and line, key or column) when either is
// missing or malformed.
RunData read_run_folder(const std::string& folder, bool with_metrics = true);

// A run folder to merge, and the condition it ran under.
struct RunRef {
  std::string folder;
  std::string condition;  // the sweep condition's label ("key=value,..."); "" for a plain run folder
  std::vector<std::pair<std::string, std::string>> values;  // the varied keys and their values
};

// What `dsmcl plot DIR...` merges: a sweep folder (DIR/sweep.json) gives its
// planned runs, a run folder (DIR/summary.json) itself. Throws
// world::InputError for a path that is neither. Runs not yet complete are
// left out and counted in `missing` (a sweep still running, or a shard not
// yet done).
struct Collected {
  std::vector<RunRef> runs;
  std::vector<std::string> missing;  // planned or given run folders that are not complete
};
Collected collect_runs(const std::vector<std::string>& paths);

// `dsmcl plot --by KEY,...`: keeps only these varied keys in every run's
// condition (in the order given), so runs that differ only in the others
// (a start pose, say) fall into one group. Throws world::InputError at
// `--by` for a key that no run varies.
void group_by_keys(std::vector<RunRef>& runs, const std::vector<std::string>& keys);

// `dsmcl plot --localizers NAME,...`: drops every other localizer from the
// runs. Throws world::InputError at `--localizers` for a name no run has.
void keep_localizers(std::vector<RunData>& runs, const std::vector<std::string>& names);

}  // namespace experiments
