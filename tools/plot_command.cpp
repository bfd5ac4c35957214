// `dsmcl plot`: merges sweep folders and run folders into the paper's Fig. 7
// (a metric against time, mean and 95% band per localizer and condition)
// and its table beside it (FILE.csv, FILE.md). The work is in
// experiments/aggregate.h and experiments/figure.h.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "experiments/aggregate.h"
#include "experiments/figure.h"
#include "experiments/run_folder.h"
#include "world/atomic_file.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace tools {
namespace {

std::string default_title(const experiments::Aggregate& a, bool merged) {
  std::size_t lo = SIZE_MAX, hi = 0;
  for (const auto& c : a.curves) lo = std::min(lo, c.runs), hi = std::max(hi, c.runs);
  std::string names;
  for (const std::string& s : a.scenarios) names += (names.empty() ? "" : ", ") + s;
  const std::string seeds = lo == hi ? std::to_string(hi) : std::to_string(lo) + "-" + std::to_string(hi);
  const char* unit = merged ? (hi == 1 ? " run" : " runs") : (hi == 1 ? " seed" : " seeds");
  return names + ": mean and 95% confidence band over " + seeds + unit;
}

// "a,b" -> {a, b}; "" -> {}; an empty item is an error at `option`.
std::vector<std::string> comma_list(const std::string& text, const char* option, const std::string& what) {
  std::vector<std::string> items;
  for (std::size_t from = 0; !text.empty() && from <= text.size();) {
    const std::size_t comma = std::min(text.find(',', from), text.size());
    if (comma == from) throw world::InputError(option, 0, "", "expected " + what + " separated by commas, got '" + text + "'");
    items.push_back(text.substr(from, comma - from));
    from = comma + 1;
  }
  return items;
}

}  // namespace

int run_plot_command(const PlotCommandOptions& o) {
  const experiments::Metric metric = experiments::parse_metric(o.metric);
  const fs::path out(o.out);
  if (out.extension() != ".png" && out.extension() != ".pdf")
    throw world::InputError("--out", 0, "", "expected a .png or .pdf file, got '" + o.out + "'");
  if (o.inputs.empty()) throw world::InputError("plot", 0, "", "expected sweep folders or run folders to merge");
  // The figure and the tables beside it, checked before any is written.
  const fs::path stem = out.parent_path() / out.stem();
  for (const std::string& file : {o.out, stem.string() + ".csv", stem.string() + ".md"}) world::check_output_file(file);

  experiments::Collected found = experiments::collect_runs(o.inputs);
  const std::vector<std::string> by = comma_list(o.by, "--by", "varied keys");
  const std::vector<std::string> localizers = comma_list(o.localizers, "--localizers", "localizer names");
  if (found.runs.empty())
    throw world::InputError(o.inputs.front(), 0, "",
                            "no complete run folder to merge (" + std::to_string(found.missing.size()) +
                                " planned or given are not complete)");
  if (!by.empty()) experiments::group_by_keys(found.runs, by);
  std::vector<experiments::RunData> runs;
  for (const auto& r : found.runs) runs.push_back(experiments::read_run_folder(r.folder));
  if (!localizers.empty()) experiments::keep_localizers(runs, localizers);
  const experiments::Aggregate a = experiments::aggregate(runs, found.runs, metric);

  experiments::FigureOptions fo;
  fo.out_file = o.out;
  fo.y_label = experiments::axis_label(metric);
  fo.title = o.title.empty() ? default_title(a, !by.empty()) : o.title;
  fo.log_y = o.log_y;
  experiments::draw_figure(a.curves, fo);
  std::string md = experiments::table_markdown(a);
  if (!by.empty()) {
    std::string keys;
    for (const std::string& k : by) keys += (keys.empty() ? "" : ", ") + k;
    md += "\nGrouped by " + keys + ": a row merges every run with its values, whatever the other varied keys (its "
          "\"seeds\" counts those runs).\n";
  }
  world::write_file_atomically(stem.string() + ".csv", experiments::table_csv(a));
  world::write_file_atomically(stem.string() + ".md", md);

  std::printf("dsmcl plot: %zu run folders, %zu curves (%s) -> %s\n", runs.size(), a.curves.size(),
              experiments::metric_column(metric).c_str(), o.out.c_str());
  if (!found.missing.empty())
    std::printf("left out %zu run folders that are not complete (a sweep still running?), e.g. %s\n",
                found.missing.size(), found.missing.front().c_str());
  std::printf("\n%s\ntable: %s.csv, %s.md\n", md.c_str(), stem.string().c_str(), stem.string().c_str());
  return 0;
}

Command plot_command() {
  auto o = std::make_shared<PlotCommandOptions>();
  Command c("plot", "Merge sweep or run folders into an error-against-time figure (mean, 95% band) and a table",
            [o] { return run_plot_command(*o); });
  c.example("dsmcl plot sweeps/tracking --out tracking.png");
  c.option("folders", o->inputs, "Sweep folders (with sweep.json) or run folders (with summary.json)").required();
  c.option("--out", o->out, "Figure: FILE.png or FILE.pdf; the table goes beside it as FILE.csv and FILE.md").required();
  c.option("--metric", o->metric, "error (of the estimate), sample_error (the paper's: mean over all samples) or particles")
      .show_default();
  c.flag("--log-y", o->log_y, "Logarithmic y axis");
  c.option("--title", o->title, "Title above the figure (default: scenario and seed count)");
  c.option("--by", o->by,
           "Group by these varied keys only (comma-separated): runs that differ only in the other varied keys "
           "(start poses, say) are merged into one curve and row");
  c.option("--localizers", o->localizers, "Draw and tabulate only these localizers (comma-separated)");
  return c;
}

}  // namespace tools
