#pragma once
// Merging run folders into the paper's Fig. 7 (a metric against time, mean
// and 95% band over seeds, one curve per localizer and condition) and its
// table (convergence, error after convergence, share converged).

#include <string>
#include <utility>
#include <vector>

#include "experiments/run_folder.h"
#include "experiments/statistics.h"

namespace experiments {

// Which metrics.csv column a figure draws.
enum class Metric { error, sample_error, particles };
// "error" | "sample_error" | "particles"; throws world::InputError (file "--metric").
Metric parse_metric(const std::string& name);
std::string metric_column(Metric metric);  // error_m, sample_error_m, particles
std::string axis_label(Metric metric);     // with its unit

// The runs of one localizer under one condition of one scenario.
struct GroupKey {
  std::string scenario;
  std::string condition;  // "key=value,..." or ""
  std::vector<std::pair<std::string, std::string>> values;
  std::string localizer;
};

struct Curve {
  GroupKey key;
  std::string label;      // legend text
  std::size_t runs = 0;   // run folders in the group
  std::vector<double> t;  // seconds from the start, a common grid
  std::vector<double> mean, low, high;  // low/high NaN where fewer than 2 runs cover t
  std::vector<std::size_t> n;           // runs covering each t
};

struct TableRow {
  GroupKey key;
  std::size_t runs = 0;
  Share converged;                     // seeds with converged_at_s, Wilson 95%
  Estimate convergence_time_s;         // converged_at_s over the converged seeds, t 95%
  Estimate error_after_convergence_m;  // rmse_after_convergence_m over the converged seeds, t 95%
  Share recovered;                     // kidnaps (summary.json recoveries) recovered from, Wilson 95%
  Estimate recovery_time_s;            // over the recovered kidnaps, t 95%
};

struct Aggregate {
  std::vector<Curve> curves;     // in order of first appearance: scenario, condition, localizer
  std::vector<TableRow> table;   // the same groups, the same order
  std::vector<std::string> varied_keys;  // every varied key, in order of first appearance
  std::vector<std::string> scenarios;
};

// `runs[i]` ran under `refs[i]` (same length). Each group's curve is on a
// grid from 0 with the median scan interval of its runs as step; a run
// covers a grid time from its first to its last scan and gives there the
// value of its last scan at or before it (in simulation, where every run's
// scans fall on the same stamps, exactly the rows of metrics.csv).
Aggregate aggregate(const std::vector<RunData>& runs, const std::vector<RunRef>& refs, Metric metric);

// The table as CSV (one row per group, a column per varied key, intervals
// as _low/_high columns, empty where undefined) and as Markdown (with a
// note saying which intervals these are).
std::string table_csv(const Aggregate& a);
std::string table_markdown(const Aggregate& a);

}  // namespace experiments
