#include "experiments/sweep_plan.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "run_folder/text.h"  // json_escape
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace experiments {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::uint64_t parse_seed(const std::string& item, const std::string& whole) {
  if (item.empty() || item.size() > 19 ||
      !std::all_of(item.begin(), item.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    throw world::InputError("--seeds", 0, "",
                            "expected seeds as 1-20 or 1,3,5 (non-negative integers), got '" + item + "' in '" +
                                whole + "'");
  return std::stoull(item);
}

std::size_t parse_count(const std::string& item, const std::string& whole) {
  if (item.empty() || item.size() > 9 ||
      !std::all_of(item.begin(), item.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    throw world::InputError("--shard", 0, "", "expected i/n with integers 0 <= i < n, got '" + whole + "'");
  return std::stoul(item);
}

std::string folder_part(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '=' || c == '-')
               ? c
               : '_';
  return out;
}

std::string quoted(const std::string& s) { return "\"" + run_folder::json_escape(s) + "\""; }

// Reading sweep.json back (yaml-cpp reads JSON), with the file and key in every error.
class JsonReader {
 public:
  explicit JsonReader(std::string path) : path_(std::move(path)) {
    try {
      root_ = YAML::LoadFile(path_);
    } catch (const YAML::BadFile&) {
      throw world::InputError(path_, 0, "", "cannot read the file");
    } catch (const YAML::Exception& e) {
      throw world::InputError(path_, e.mark.line + 1, "", "not valid JSON: " + e.msg);
    }
    if (!root_.IsMap()) throw world::InputError(path_, 0, "", "expected a JSON object");
  }
  YAML::Node at(const YAML::Node& parent, const std::string& key, const std::string& where) const {
    const YAML::Node n = parent[key];
    if (!n) throw error(where.empty() ? key : where + "." + key, "missing");
    return n;
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) throw error(key, "expected a string");
    return n.as<std::string>();
  }
  std::uint64_t integer(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      throw error(key, "expected a non-negative integer");
    }
  }
  YAML::Node list(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) throw error(key, "expected a list");
    return n;
  }
  world::InputError error(const std::string& key, const std::string& what) const {
    return world::InputError(path_, 0, key, what);
  }
  const YAML::Node& root() const { return root_; }

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace

std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  std::stringstream ss(text);
  std::string item;
  const auto add = [&](std::uint64_t s) {
    if (!seen.insert(s).second)
      throw world::InputError("--seeds", 0, "", "seed " + std::to_string(s) + " is given twice in '" + text + "'");
    seeds.push_back(s);
  };
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    const auto dash = item.find('-');
    if (dash == std::string::npos) {
      add(parse_seed(item, text));
      continue;
    }
    const std::uint64_t a = parse_seed(trim(item.substr(0, dash)), text);
    const std::uint64_t b = parse_seed(trim(item.substr(dash + 1)), text);
    if (b < a) throw world::InputError("--seeds", 0, "", "range '" + item + "' ends before it starts");
    if (b - a >= 1000000) throw world::InputError("--seeds", 0, "", "range '" + item + "' holds a million seeds or more");
    for (std::uint64_t s = a;; ++s) {
      add(s);
      if (s == b) break;
    }
  }
  if (seeds.empty() || (!text.empty() && text.back() == ','))
    throw world::InputError("--seeds", 0, "", "expected seeds as 1-20 or 1,3,5, got '" + text + "'");
  return seeds;
}

std::string format_seeds(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(seeds[i]);
    if (j > i) out += (j == i + 1 ? "," : "-") + std::to_string(seeds[j]);
    i = j + 1;
  }
  return out;
}

Vary parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw world::InputError("--vary", 0, "", "expected key.path=v1,v2,..., got '" + text + "'");
  Vary v;
  v.key = trim(text.substr(0, eq));
  if (v.key.empty()) throw world::InputError("--vary", 0, "", "expected a key before '=' in '" + text + "'");
  const std::string values = text.substr(eq + 1);
  int depth = 0;
  std::string cur;
  const auto push = [&] {
    const std::string t = trim(cur);
    if (t.empty()) throw world::InputError("--vary", 0, v.key, "expected values separated by commas, got an empty one in '" + text + "'");
    if (std::find(v.values.begin(), v.values.end(), t) != v.values.end())
      throw world::InputError("--vary", 0, v.key, "value '" + t + "' is given twice");
    v.values.push_back(t);
    cur.clear();
  };
  for (char c : values) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (depth < 0) break;
    if (c == ',' && depth == 0) {
      push();
      continue;
    }
    cur += c;
  }
  if (depth != 0) throw world::InputError("--vary", 0, v.key, "unbalanced brackets in '" + values + "'");
  push();
  return v;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos)
    throw world::InputError("--shard", 0, "", "expected i/n with integers 0 <= i < n, got '" + text + "'");
  Shard s;
  s.index = parse_count(trim(text.substr(0, slash)), text);
  s.count = parse_count(trim(text.substr(slash + 1)), text);
  if (s.count == 0 || s.index >= s.count)
    throw world::InputError("--shard", 0, "", "expected i/n with integers 0 <= i < n, got '" + text + "'");
  return s;
}

SweepPlan make_plan(const std::string& scenario_file, const std::string& scenario_name,
                    const std::vector<std::string>& sets, const std::string& calibration,
                    const std::vector<Vary>& vary, const std::vector<std::uint64_t>& seeds) {
  if (seeds.empty()) throw world::InputError("--seeds", 0, "", "expected at least one seed");
  SweepPlan p{scenario_file, scenario_name, sets, calibration, vary, seeds, {}, {}};
  std::set<std::string> keys;
  for (const Vary& v : vary) {
    if (!keys.insert(v.key).second) throw world::InputError("--vary", 0, v.key, "key is varied twice");
    if (v.values.empty()) throw world::InputError("--vary", 0, v.key, "expected at least one value");
  }
  // Cartesian product, the first key varying slowest (an odometer).
  std::vector<std::size_t> digit(vary.size(), 0);
  std::map<std::string, std::string> folders;  // folder -> label, to catch collisions
  for (;;) {
    Condition c;
    for (std::size_t k = 0; k < vary.size(); ++k) {
      c.values.emplace_back(vary[k].key, vary[k].values[digit[k]]);
      const std::string kv = vary[k].key + "=" + vary[k].values[digit[k]];
      c.label += (k ? "," : "") + kv;
      c.folder += (k ? "," : "") + folder_part(kv);
    }
    if (c.folder.empty()) c.folder = "base";
    if (!folders.emplace(c.folder, c.label).second)
      throw world::InputError("--vary", 0, "",
                              "'" + folders[c.folder] + "' and '" + c.label + "' would share the folder '" + c.folder +
                                  "': use values that differ in letters, digits or ._+=-");
    p.conditions.push_back(std::move(c));
    std::size_t k = vary.size();
    while (k > 0 && ++digit[k - 1] == vary[k - 1].values.size()) digit[--k] = 0;
    if (k == 0) break;
  }
  for (std::size_t c = 0; c < p.conditions.size(); ++c)
    for (std::uint64_t s : seeds) {
      const std::string name = "seed" + std::to_string(s);
      p.runs.push_back({c, s, p.conditions[c].folder + "/" + name, "logs/" + p.conditions[c].folder + "/" + name + ".log"});
    }
  return p;
}

std::vector<std::size_t> shard_runs(const SweepPlan& plan, const Shard& shard) {
  std::vector<std::size_t> out;
  for (std::size_t i = shard.index; i < plan.runs.size(); i += shard.count) out.push_back(i);
  return out;
}

std::vector<std::string> run_overrides(const SweepPlan& plan, const PlannedRun& run) {
  std::vector<std::string> out = plan.sets;
  for (const auto& [key, value] : plan.conditions.at(run.condition).values) out.push_back(key + "=" + value);
  return out;
}

std::vector<std::string> run_arguments(const SweepPlan& plan, const PlannedRun& run, const std::string& out_dir,
                                       bool overwrite) {
  std::vector<std::string> a = {"run", plan.scenario_file, "--seed", std::to_string(run.seed)};
  for (const std::string& s : run_overrides(plan, run)) a.insert(a.end(), {"--set", s});
  if (!plan.calibration.empty()) a.insert(a.end(), {"--calibration", plan.calibration});
  a.insert(a.end(), {"--out", out_dir, "--quiet"});
  if (overwrite) a.push_back("--overwrite");
  return a;
}

std::string sweep_json(const SweepPlan& p) {
  std::ostringstream j;
  j << "{\n  \"scenario\": " << quoted(p.scenario_name) << ",\n  \"scenario_file\": " << quoted(p.scenario_file)
    << ",\n  \"calibration\": " << quoted(p.calibration) << ",\n  \"sets\": [";
  for (std::size_t i = 0; i < p.sets.size(); ++i) j << (i ? ", " : "") << quoted(p.sets[i]);
  j << "],\n  \"vary\": [";
  for (std::size_t i = 0; i < p.vary.size(); ++i) {
    j << (i ? ", " : "") << "{\"key\": " << quoted(p.vary[i].key) << ", \"values\": [";
    for (std::size_t k = 0; k < p.vary[i].values.size(); ++k) j << (k ? ", " : "") << quoted(p.vary[i].values[k]);
    j << "]}";
  }
  j << "],\n  \"seeds\": [";
  for (std::size_t i = 0; i < p.seeds.size(); ++i) j << (i ? ", " : "") << p.seeds[i];
  j << "],\n  \"conditions\": [";
  for (std::size_t i = 0; i < p.conditions.size(); ++i) {
    const Condition& c = p.conditions[i];
    j << (i ? "," : "") << "\n    {\"folder\": " << quoted(c.folder) << ", \"label\": " << quoted(c.label)
      << ", \"values\": {";
    for (std::size_t k = 0; k < c.values.size(); ++k)
      j << (k ? ", " : "") << quoted(c.values[k].first) << ": " << quoted(c.values[k].second);
    j << "}}";
  }
  j << "\n  ],\n  \"runs\": [";
  for (std::size_t i = 0; i < p.runs.size(); ++i) {
    const PlannedRun& r = p.runs[i];
    j << (i ? "," : "") << "\n    {\"condition\": " << r.condition << ", \"seed\": " << r.seed
      << ", \"folder\": " << quoted(r.folder) << ", \"log\": " << quoted(r.log) << "}";
  }
  j << "\n  ]\n}\n";
  return j.str();
}

SweepPlan read_sweep_json(const std::string& path) {
  const JsonReader in(path);
  const YAML::Node& root = in.root();
  SweepPlan p;
  p.scenario_name = in.text(in.at(root, "scenario", ""), "scenario");
  p.scenario_file = in.text(in.at(root, "scenario_file", ""), "scenario_file");
  p.calibration = in.text(in.at(root, "calibration", ""), "calibration");
  for (const auto& s : in.list(in.at(root, "sets", ""), "sets")) p.sets.push_back(in.text(s, "sets"));
  for (const auto& v : in.list(in.at(root, "vary", ""), "vary")) {
    Vary vary;
    vary.key = in.text(in.at(v, "key", "vary"), "vary.key");
    for (const auto& x : in.list(in.at(v, "values", "vary"), "vary.values")) vary.values.push_back(in.text(x, "vary.values"));
    p.vary.push_back(std::move(vary));
  }
  for (const auto& s : in.list(in.at(root, "seeds", ""), "seeds")) p.seeds.push_back(in.integer(s, "seeds"));
  for (const auto& c : in.list(in.at(root, "conditions", ""), "conditions")) {
    Condition cond;
    cond.folder = in.text(in.at(c, "folder", "conditions"), "conditions.folder");
    cond.label = in.text(in.at(c, "label", "conditions"), "conditions.label");
    const YAML::Node values = in.at(c, "values", "conditions");
    if (!values.IsMap()) throw in.error("conditions.values", "expected an object");
    for (const auto& kv : values) cond.values.emplace_back(kv.first.as<std::string>(), in.text(kv.second, "conditions.values"));
    p.conditions.push_back(std::move(cond));
  }
  for (const auto& r : in.list(in.at(root, "runs", ""), "runs")) {
    PlannedRun run;
    run.condition = in.integer(in.at(r, "condition", "runs"), "runs.condition");
    if (run.condition >= p.conditions.size()) throw in.error("runs.condition", "expected an index into conditions");
    run.seed = in.integer(in.at(r, "seed", "runs"), "runs.seed");
    run.folder = in.text(in.at(r, "folder", "runs"), "runs.folder");
    run.log = in.text(in.at(r, "log", "runs"), "runs.log");
    p.runs.push_back(std::move(run));
  }
  return p;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_script(const SweepPlan& p, const SlurmOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by dsmcl sweep --slurm: task k of this job array runs shard k of " << o.tasks << ".\n"
    << "# Submit with: sbatch " << shell_quote(o.out_dir + "/sweep.slurm") << "\n"
    << "# Merge when done: dsmcl plot " << shell_quote(o.out_dir) << " --out figure.png\n"
    << "#SBATCH --job-name=dsmcl-" << p.scenario_name << "\n"
    << "#SBATCH --array=0-" << (o.tasks - 1) << "\n"
    << "#SBATCH --cpus-per-task=" << o.jobs_per_task << "\n"
    << "#SBATCH --output=" << (fs::path(o.work_dir) / o.out_dir / "logs").string() << "/slurm-%A_%a.out\n";
  for (const std::string& l : o.sbatch_lines) s << "#SBATCH " << l << "\n";
  s << "set -eu\n"
    << "cd " << shell_quote(o.work_dir) << "\n"
    << "exec " << shell_quote(o.dsmcl) << " sweep " << shell_quote(p.scenario_file) << " --seeds "
    << format_seeds(p.seeds);
  for (const std::string& x : p.sets) s << " --set " << shell_quote(x);
  for (const Vary& v : p.vary) {
    std::string values;
    for (std::size_t i = 0; i < v.values.size(); ++i) values += (i ? "," : "") + v.values[i];
    s << " --vary " << shell_quote(v.key + "=" + values);
  }
  if (!p.calibration.empty()) s << " --calibration " << shell_quote(p.calibration);
  s << " --jobs " << o.jobs_per_task << " --shard \"${SLURM_ARRAY_TASK_ID}/" << o.tasks << "\" --out "
    << shell_quote(o.out_dir) << "\n";
  return s.str();
}

}  // namespace experiments
