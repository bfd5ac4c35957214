#include "experiments/aggregate.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "run_folder/summary_json.h"  // kConvergedBelowM
#include "run_folder/text.h"          // csv_field
#include "world/input_error.h"

namespace experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<double>& column(const Series& s, Metric m) {
  switch (m) {
    case Metric::error: return s.error_m;
    case Metric::sample_error: return s.sample_error_m;
    case Metric::particles: return s.particles;
  }
  return s.error_m;
}

bool same_group(const GroupKey& a, const GroupKey& b) {
  return a.scenario == b.scenario && a.condition == b.condition && a.localizer == b.localizer;
}

std::string last_component(const std::string& key) {
  const auto dot = key.find_last_of('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// A value that names a file (a calibration) by its file name: the folders
// made docs/results.md's calibration legend wider than the figure.
std::string short_value(const std::string& value) {
  const std::size_t slash = value.find_last_of('/');
  return slash == std::string::npos || slash + 1 == value.size() ? value : value.substr(slash + 1);
}

// Legend text: the localizer, then each varied value under its key's last
// component (the whole key where two varied keys share it), then the
// scenario when curves of several are drawn.
std::string legend(const GroupKey& k, const std::vector<std::string>& keys, bool several_scenarios) {
  std::map<std::string, int> shared;
  for (const std::string& key : keys) ++shared[last_component(key)];
  std::string s = k.localizer;
  for (const auto& [key, value] : k.values)
    s += ", " + (shared[last_component(key)] > 1 ? key : last_component(key)) + " = " + short_value(value);
  if (several_scenarios) s = k.scenario + ": " + s;
  return s;
}

double median_step(const std::vector<const Series*>& series) {
  std::vector<double> steps;
  for (const Series* s : series)
    for (std::size_t i = 1; i < s->t.size(); ++i)
      if (s->t[i] > s->t[i - 1]) steps.push_back(s->t[i] - s->t[i - 1]);
  if (steps.empty()) return 1.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

Curve make_curve(const GroupKey& key, const std::vector<const Series*>& series, Metric metric) {
  Curve c;
  c.key = key;
  c.runs = series.size();
  const double step = median_step(series);
  const double tol = 1e-3 * step;  // stamps a rounding error off the grid still count
  double end = 0.0;
  for (const Series* s : series)
    if (!s->t.empty()) end = std::max(end, s->t.back());
  const auto points = static_cast<std::size_t>(std::floor(end / step + 1e-3)) + 1;
  std::vector<std::size_t> next(series.size(), 0);  // per run: first row after the grid time
  std::map<std::size_t, double> t_of_n;             // t(0.975, n - 1), computed once per n
  for (std::size_t g = 0; g < points; ++g) {
    const double t = static_cast<double>(g) * step;
    std::vector<double> values;
    for (std::size_t r = 0; r < series.size(); ++r) {
      const Series& s = *series[r];
      while (next[r] < s.t.size() && s.t[next[r]] <= t + tol) ++next[r];
      if (next[r] == 0 || s.t.back() + tol < t) continue;  // before its first scan, or past its last
      const double v = column(s, metric)[next[r] - 1];
      if (std::isfinite(v)) values.push_back(v);
    }
    const std::size_t n = values.size();
    if (n == 0) continue;
    const double nn = static_cast<double>(n);
    double mean = 0.0, var = 0.0;
    for (double v : values) mean += v;
    mean /= nn;
    double low = kNaN, high = kNaN;
    if (n >= 2) {
      for (double v : values) var += (v - mean) * (v - mean);
      var /= nn - 1.0;
      auto it = t_of_n.find(n);
      if (it == t_of_n.end()) it = t_of_n.emplace(n, t_quantile(0.975, nn - 1.0)).first;
      const double half = it->second * std::sqrt(var / nn);
      low = mean - half, high = mean + half;
    }
    c.t.push_back(t), c.mean.push_back(mean), c.low.push_back(low), c.high.push_back(high), c.n.push_back(n);
  }
  return c;
}

TableRow make_row(const GroupKey& key, const std::vector<const LocalizerFigures*>& figures) {
  TableRow row;
  row.key = key;
  row.runs = figures.size();
  std::vector<double> times, errors;
  for (const LocalizerFigures* f : figures) {
    if (!f->converged_at_s) continue;
    times.push_back(*f->converged_at_s);
    errors.push_back(f->rmse_after_convergence_m.value_or(kNaN));
  }
  std::vector<double> recoveries;
  std::size_t kidnaps = 0;
  for (const LocalizerFigures* f : figures)
    for (const auto& r : f->recovery_times_s) {
      ++kidnaps;
      if (r) recoveries.push_back(*r);
    }
  row.recovered = wilson_interval(recoveries.size(), kidnaps);
  row.recovery_time_s = mean_t_interval(recoveries, 0.0);
  row.converged = wilson_interval(times.size(), figures.size());
  row.convergence_time_s = mean_t_interval(times, 0.0);
  row.error_after_convergence_m = mean_t_interval(errors, 0.0);
  return row;
}

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string fmt(const std::optional<double>& v, const char* f) { return v ? fmt(*v, f) : ""; }

std::string md_field(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string value_of(const GroupKey& k, const std::string& key) {
  for (const auto& [name, value] : k.values)
    if (name == key) return value;
  return "";
}

std::string interval_text(const Estimate& e, const char* f, const std::string& unit) {
  if (e.n == 0) return "-";
  std::string s = fmt(e.mean, f) + unit;
  if (e.low) s += " [" + fmt(*e.low, f) + ", " + fmt(*e.high, f) + "]";
  return s;
}

}  // namespace

Metric parse_metric(const std::string& name) {
  if (name == "error") return Metric::error;
  if (name == "sample_error") return Metric::sample_error;
  if (name == "particles") return Metric::particles;
  throw world::InputError("--metric", 0, "", "expected error, sample_error or particles, got '" + name + "'");
}

std::string metric_column(Metric m) {
  switch (m) {
    case Metric::error: return "error_m";
    case Metric::sample_error: return "sample_error_m";
    case Metric::particles: return "particles";
  }
  return "";
}

std::string axis_label(Metric m) {
  switch (m) {
    case Metric::error: return "position error of the estimate (m)";
    case Metric::sample_error: return "mean distance of the samples from the robot (m)";
    case Metric::particles: return "particles";
  }
  return "";
}

Aggregate aggregate(const std::vector<RunData>& runs, const std::vector<RunRef>& refs, Metric metric) {
  assert(runs.size() == refs.size());
  Aggregate a;
  std::vector<GroupKey> keys;
  std::vector<std::vector<const Series*>> series;
  std::vector<std::vector<const LocalizerFigures*>> figures;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunData& run = runs[i];
    if (std::find(a.scenarios.begin(), a.scenarios.end(), run.scenario) == a.scenarios.end())
      a.scenarios.push_back(run.scenario);
    for (const auto& [key, value] : refs[i].values)
      if (std::find(a.varied_keys.begin(), a.varied_keys.end(), key) == a.varied_keys.end())
        a.varied_keys.push_back(key);
    for (const std::string& loc : run.localizers) {
      const GroupKey k{run.scenario, refs[i].condition, refs[i].values, loc};
      auto it = std::find_if(keys.begin(), keys.end(), [&](const GroupKey& g) { return same_group(g, k); });
      const auto g = static_cast<std::size_t>(it - keys.begin());
      if (it == keys.end()) {
        keys.push_back(k);
        series.emplace_back();
        figures.emplace_back();
      }
      const auto s = run.series.find(loc);
      if (s != run.series.end()) series[g].push_back(&s->second);
      figures[g].push_back(&run.figures.at(loc));
    }
  }
  for (std::size_t g = 0; g < keys.size(); ++g) {
    Curve c = make_curve(keys[g], series[g], metric);
    c.label = legend(keys[g], a.varied_keys, a.scenarios.size() > 1);
    a.curves.push_back(std::move(c));
    a.table.push_back(make_row(keys[g], figures[g]));
  }
  return a;
}

std::string table_csv(const Aggregate& a) {
  std::ostringstream out;
  out << "scenario,localizer,condition";
  for (const std::string& k : a.varied_keys) out << ',' << run_folder::csv_field(k);
  out << ",runs,converged,converged_share,converged_share_low,converged_share_high,"
         "convergence_time_s,convergence_time_low_s,convergence_time_high_s,"
         "error_after_convergence_m,error_after_convergence_low_m,error_after_convergence_high_m,"
         "kidnaps,recovered,recovered_share,recovery_time_s,recovery_time_low_s,recovery_time_high_s\n";
  for (const TableRow& r : a.table) {
    out << run_folder::csv_field(r.key.scenario) << ',' << run_folder::csv_field(r.key.localizer) << ',' << run_folder::csv_field(r.key.condition);
    for (const std::string& k : a.varied_keys) out << ',' << run_folder::csv_field(value_of(r.key, k));
    out << ',' << r.runs << ',' << r.converged.k << ',' << fmt(r.converged.share, "%.4f") << ','
        << fmt(r.converged.low, "%.4f") << ',' << fmt(r.converged.high, "%.4f") << ','
        << fmt(r.convergence_time_s.mean, "%.3f") << ',' << fmt(r.convergence_time_s.low, "%.3f") << ','
        << fmt(r.convergence_time_s.high, "%.3f") << ',' << fmt(r.error_after_convergence_m.mean, "%.4f") << ','
        << fmt(r.error_after_convergence_m.low, "%.4f") << ',' << fmt(r.error_after_convergence_m.high, "%.4f")
        << ',' << r.recovered.n << ',' << r.recovered.k << ',' << fmt(r.recovered.share, "%.4f") << ','
        << fmt(r.recovery_time_s.mean, "%.3f") << ',' << fmt(r.recovery_time_s.low, "%.3f") << ','
        << fmt(r.recovery_time_s.high, "%.3f") << '\n';
  }
  return out.str();
}

std::string table_markdown(const Aggregate& a) {
  std::ostringstream out;
  const bool scenario_column = a.scenarios.size() > 1, condition_column = !a.varied_keys.empty();
  const bool kidnaps = std::any_of(a.table.begin(), a.table.end(), [](const TableRow& r) { return r.recovered.n > 0; });
  out << '|' << (scenario_column ? " scenario |" : "") << " localizer |" << (condition_column ? " condition |" : "")
      << " seeds | converged | convergence time (s) | RMS error after convergence (m) |"
      << (kidnaps ? " kidnaps recovered | recovery time (s) |" : "") << "\n|" << (scenario_column ? "---|" : "")
      << "---|" << (condition_column ? "---|" : "") << "---:|---:|---:|---:|" << (kidnaps ? "---:|---:|" : "") << '\n';
  for (const TableRow& r : a.table) {
    out << '|';
    if (scenario_column) out << ' ' << md_field(r.key.scenario) << " |";
    out << ' ' << md_field(r.key.localizer) << " |";
    if (condition_column) out << ' ' << md_field(r.key.condition) << " |";
    out << ' ' << r.runs << " | " << r.converged.k << '/' << r.converged.n << " = "
        << fmt(100.0 * r.converged.share, "%.0f") << "% [" << fmt(100.0 * r.converged.low, "%.0f") << ", "
        << fmt(100.0 * r.converged.high, "%.0f") << "] | " << interval_text(r.convergence_time_s, "%.2f", "")
        << " | " << interval_text(r.error_after_convergence_m, "%.3f", "") << " |";
    if (kidnaps)
      out << ' ' << r.recovered.k << '/' << r.recovered.n << " = " << fmt(100.0 * r.recovered.share, "%.0f") << "% ["
          << fmt(100.0 * r.recovered.low, "%.0f") << ", " << fmt(100.0 * r.recovered.high, "%.0f") << "] | "
          << interval_text(r.recovery_time_s, "%.2f", "") << " |";
    out << '\n';
  }
  out << "\nMeans with 95% confidence intervals in brackets: Student's t over the converged seeds for the "
         "convergence time and the RMS position error after convergence (no interval with fewer than 2; cut at 0), "
         "Wilson's score interval for the share of seeds converged. Converged: the position error stays below "
      << fmt(run_folder::kConvergedBelowM, "%.1f") << " m from then on (scenarios/metrics.h).\n";
  if (kidnaps)
    out << "Kidnaps: summary.json's recoveries (recovered: converged again after the kidnap, scenarios/metrics.h); "
           "the share with Wilson's interval, the mean recovery time over the recovered ones with Student's t.\n";
  return out.str();
}

}  // namespace experiments
