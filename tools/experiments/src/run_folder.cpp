#include "experiments/run_folder.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "experiments/sweep_plan.h"
#include "run_folder/files.h"
#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace experiments {
namespace {

void read_metrics(RunData& run) {
  using run_folder::MetricsColumn;
  const std::string file = run.folder + "/" + run_folder::kMetricsCsv;
  // The columns the figures draw, and no other (a plot reads many runs).
  const std::vector<run_folder::MetricsCsvRow> rows = run_folder::read_metrics_csv(
      file, {MetricsColumn::t, MetricsColumn::localizer, MetricsColumn::error_m, MetricsColumn::sample_error_m,
             MetricsColumn::particles, MetricsColumn::robot});
  for (const std::string& name : run.localizers) run.series[name];
  for (const run_folder::MetricsCsvRow& r : rows) {
    // A team's summary names its localizers "<robot>_<localizer>", a lone robot's by name.
    std::string key = r.robot + "_" + r.localizer;
    if (run.series.count(key) == 0) key = r.localizer;
    const auto it = run.series.find(key);
    if (it == run.series.end())
      throw world::InputError(file, r.line, "localizer", "'" + key + "' is not a localizer of summary.json");
    Series& s = it->second;
    s.t.push_back(r.values.t);
    s.error_m.push_back(r.values.error_m);
    s.sample_error_m.push_back(r.values.sample_error_m);
    s.particles.push_back(static_cast<double>(r.values.particles));
  }
}

void add_run_folder(Collected& out, const std::string& folder) {
  if (run_complete(folder)) out.runs.push_back({folder, "", {}});
  else out.missing.push_back(folder);
}

}  // namespace

bool run_complete(const std::string& folder) {
  return run_folder::summary_complete(folder + "/" + run_folder::kSummaryJson);
}

RunData read_run_folder(const std::string& folder, bool with_metrics) {
  const run_folder::Summary summary = run_folder::read_summary_json(folder + "/" + run_folder::kSummaryJson);
  RunData run;
  run.folder = folder;
  run.scenario = summary.scenario;
  run.seed = summary.seed;
  run.complete = summary.complete;
  for (const run_folder::SummaryLocalizer& l : summary.localizers) {
    LocalizerFigures f;
    f.converged_at_s = l.figures.converged_at_s;
    f.rmse_after_convergence_m = l.figures.rmse_after_convergence_m;
    f.final_error_m = l.figures.final_error_m;
    f.mean_particles = l.figures.mean_particles;
    f.recovery_times_s = l.recovery_times_s;
    run.localizers.push_back(l.name);
    run.figures[l.name] = f;
  }
  if (with_metrics) read_metrics(run);
  return run;
}

Collected collect_runs(const std::vector<std::string>& paths) {
  Collected out;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_regular_file(fs::path(p) / "sweep.json", ec)) {
      const SweepPlan plan = read_sweep_json(p + "/sweep.json");
      for (const PlannedRun& r : plan.runs) {
        const std::string folder = (fs::path(p) / r.folder).string();
        if (run_complete(folder))
          out.runs.push_back({folder, plan.conditions[r.condition].label, plan.conditions[r.condition].values});
        else
          out.missing.push_back(folder);
      }
    } else if (fs::is_regular_file(fs::path(p) / run_folder::kSummaryJson, ec)) {
      add_run_folder(out, p);
    } else {
      throw world::InputError(p, 0, "", "expected a sweep folder (with sweep.json) or a run folder (with summary.json)");
    }
  }
  return out;
}

void group_by_keys(std::vector<RunRef>& runs, const std::vector<std::string>& keys) {
  for (const std::string& key : keys) {
    const bool varied = std::any_of(runs.begin(), runs.end(), [&](const RunRef& r) {
      return std::any_of(r.values.begin(), r.values.end(), [&](const auto& kv) { return kv.first == key; });
    });
    if (!varied) {
      std::set<std::string> seen;
      std::string known;
      for (const RunRef& r : runs)
        for (const auto& kv : r.values)
          if (seen.insert(kv.first).second) known += (known.empty() ? "" : ", ") + kv.first;
      throw world::InputError("--by", 0, key, "expected a key the sweeps vary (" + (known.empty() ? "none" : known) + ")");
    }
  }
  for (RunRef& r : runs) {
    std::vector<std::pair<std::string, std::string>> kept;
    for (const std::string& key : keys)
      for (const auto& kv : r.values)
        if (kv.first == key) kept.push_back(kv);
    r.condition.clear();
    for (const auto& [key, value] : kept) r.condition += (r.condition.empty() ? "" : ",") + key + "=" + value;
    r.values = std::move(kept);
  }
}

void keep_localizers(std::vector<RunData>& runs, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const bool present = std::any_of(runs.begin(), runs.end(), [&](const RunData& r) { return r.figures.count(name); });
    if (!present) {
      std::set<std::string> seen;
      std::string known;
      for (const RunData& r : runs)
        for (const std::string& l : r.localizers)
          if (seen.insert(l).second) known += (known.empty() ? "" : ", ") + l;
      throw world::InputError("--localizers", 0, name, "expected a localizer of the runs (" + known + ")");
    }
  }
  const std::set<std::string> wanted(names.begin(), names.end());
  for (RunData& r : runs) {
    std::vector<std::string> kept;
    for (const std::string& l : r.localizers)
      if (wanted.count(l)) kept.push_back(l);
      else r.figures.erase(l), r.series.erase(l);
    r.localizers = std::move(kept);
  }
}

}  // namespace experiments
