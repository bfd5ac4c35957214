#include "experiments/run_folder.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "experiments/sweep_plan.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace experiments {
namespace {

std::optional<double> optional_number(const YAML::Node& n, const std::string& file, const std::string& key) {
  if (!n || n.IsNull()) return std::nullopt;
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw world::InputError(file, 0, key, "expected a number or null");
  }
}

YAML::Node load_json(const std::string& file) {
  try {
    return YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw world::InputError(file, 0, "", "cannot read the file");
  } catch (const YAML::Exception& e) {
    throw world::InputError(file, e.mark.line + 1, "", "not valid JSON: " + e.msg);
  }
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double csv_number(const std::string& field, const std::string& file, int line, const std::string& column) {
  if (field.empty()) return std::numeric_limits<double>::quiet_NaN();  // the recorder writes non-finite as empty
  try {
    std::size_t used = 0;
    const double v = std::stod(field, &used);
    if (used == field.size()) return v;
  } catch (const std::logic_error&) {
  }
  throw world::InputError(file, line, column, "expected a number, got '" + field + "'");
}

void read_metrics(RunData& run) {
  const std::string file = run.folder + "/metrics.csv";
  std::ifstream in(file);
  if (!in) throw world::InputError(file, 0, "", "cannot read the file");
  std::string line;
  if (!std::getline(in, line)) throw world::InputError(file, 1, "", "expected a header line");
  const std::vector<std::string> header = split_csv(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw world::InputError(file, 1, name, "expected this column in the header");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t ct = column("t"), cl = column("localizer"), ce = column("error_m"),
                    cs = column("sample_error_m"), cp = column("particles");
  for (const std::string& name : run.localizers) run.series[name];
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv(line);
    if (f.size() != header.size())
      throw world::InputError(file, n, "", "expected " + std::to_string(header.size()) + " fields, got " +
                                               std::to_string(f.size()));
    const auto it = run.series.find(f[cl]);
    if (it == run.series.end())
      throw world::InputError(file, n, "localizer", "'" + f[cl] + "' is not a localizer of summary.json");
    Series& s = it->second;
    s.t.push_back(csv_number(f[ct], file, n, "t"));
    s.error_m.push_back(csv_number(f[ce], file, n, "error_m"));
    s.sample_error_m.push_back(csv_number(f[cs], file, n, "sample_error_m"));
    s.particles.push_back(csv_number(f[cp], file, n, "particles"));
  }
}

void add_run_folder(Collected& out, const std::string& folder) {
  if (run_complete(folder)) out.runs.push_back({folder, "", {}});
  else out.missing.push_back(folder);
}

}  // namespace

bool run_complete(const std::string& folder) {
  try {
    const YAML::Node j = YAML::LoadFile(folder + "/summary.json");
    return j.IsMap() && j["complete"] && j["complete"].IsScalar() && j["complete"].as<std::string>() == "true";
  } catch (const YAML::Exception&) {
    return false;
  }
}

RunData read_run_folder(const std::string& folder, bool with_metrics) {
  const std::string file = folder + "/summary.json";
  const YAML::Node j = load_json(file);
  if (!j.IsMap()) throw world::InputError(file, 0, "", "expected a JSON object");
  RunData run;
  run.folder = folder;
  try {
    run.scenario = j["scenario"].as<std::string>();
    run.seed = j["seed"].as<std::uint64_t>();
    run.complete = j["complete"].as<std::string>() == "true";
  } catch (const YAML::Exception&) {
    throw world::InputError(file, 0, "", "expected keys scenario (string), seed (integer) and complete (boolean)");
  }
  const YAML::Node locs = j["localizers"];
  if (!locs || !locs.IsMap()) throw world::InputError(file, 0, "localizers", "expected an object");
  for (const auto& kv : locs) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = "localizers." + name;
    LocalizerFigures f;
    f.converged_at_s = optional_number(kv.second["converged_at_s"], file, key + ".converged_at_s");
    f.rmse_after_convergence_m =
        optional_number(kv.second["rmse_after_convergence_m"], file, key + ".rmse_after_convergence_m");
    f.final_error_m = optional_number(kv.second["final_error_m"], file, key + ".final_error_m").value_or(NAN);
    f.mean_particles = optional_number(kv.second["mean_particles"], file, key + ".mean_particles").value_or(NAN);
    if (const YAML::Node rec = kv.second["recoveries"]; rec && rec.IsSequence())
      for (std::size_t k = 0; k < rec.size(); ++k)
        f.recovery_times_s.push_back(
            optional_number(rec[k]["recovery_time_s"], file, key + ".recoveries[" + std::to_string(k) + "].recovery_time_s"));
    run.localizers.push_back(name);
    run.figures[name] = f;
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
    } else if (fs::is_regular_file(fs::path(p) / "summary.json", ec)) {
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
