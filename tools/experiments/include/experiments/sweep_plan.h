#pragma once
// What `dsmcl sweep` runs: the cartesian product of the --vary values
// (conditions) times the seeds, one run folder each, and the slice of it one
// shard runs. Pure data and text: no processes, no scenario loading.
//
// Layout of a sweep folder DIR:
//   DIR/sweep.json                    this plan (sweep_json below)
//   DIR/<condition>/seed<S>/          a run folder, as `dsmcl run` writes it
//   DIR/logs/<condition>/seed<S>.log  that run's stdout and stderr
// <condition> is "base" when nothing is varied, else "key=value" for each
// varied key, joined by ','; characters outside [A-Za-z0-9._+=-] become '_'.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace experiments {

// "1-20", "1,3,5", "1-5,10": ascending or not, duplicates refused. Throws
// world::InputError (file "--seeds") naming the offending item.
std::vector<std::uint64_t> parse_seeds(const std::string& text);
// The seeds as the shortest text parse_seeds reads back: {1,2,3,7} -> "1-3,7".
std::string format_seeds(const std::vector<std::uint64_t>& seeds);

// --vary key=v1,v2,...: values split at commas outside brackets and braces,
// so `robot.start=[1,2,0],[3,4,0]` is two values. Throws world::InputError
// (file "--vary") for a missing '=', an empty key or value, unbalanced
// brackets or a repeated value.
struct Vary {
  std::string key;
  std::vector<std::string> values;
};
Vary parse_vary(const std::string& text);

// --shard i/n: 0 <= i < n. Throws world::InputError (file "--shard").
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
};
Shard parse_shard(const std::string& text);

struct Condition {
  std::string folder;                                        // under DIR
  std::string label;                                         // "key=value,key=value", "" when nothing varies
  std::vector<std::pair<std::string, std::string>> values;   // the varied keys and their value here
};

struct PlannedRun {
  std::size_t condition = 0;  // index into SweepPlan::conditions
  std::uint64_t seed = 0;
  std::string folder;         // run folder, relative to DIR: "<condition>/seed<S>"
  std::string log;            // relative to DIR: "logs/<condition>/seed<S>.log"
};

struct SweepPlan {
  std::string scenario_file;     // as the runs get it (the sweep command makes it absolute)
  std::string scenario_name;
  std::vector<std::string> sets; // --set overrides given to every run, before the varied ones
  std::string calibration;       // --calibration for every run; empty: none
  std::vector<Vary> vary;
  std::vector<std::uint64_t> seeds;
  std::vector<Condition> conditions;  // the cartesian product, the first key varying slowest
  std::vector<PlannedRun> runs;       // conditions x seeds, condition-major
};

// Throws world::InputError (file "--vary") when a key is varied twice, or two
// conditions would share a folder name (values differing only in characters
// replaced by '_'); (file "--seeds") when there are no seeds.
SweepPlan make_plan(const std::string& scenario_file, const std::string& scenario_name,
                    const std::vector<std::string>& sets, const std::string& calibration,
                    const std::vector<Vary>& vary, const std::vector<std::uint64_t>& seeds);

// The indices into plan.runs that shard i of n runs: every n-th run from the
// i-th, so each shard gets a share of every condition. The shards of one n
// are disjoint and together are all runs.
std::vector<std::size_t> shard_runs(const SweepPlan& plan, const Shard& shard);

// The --set overrides of one run, in the order `dsmcl run` applies them:
// the sweep's own, then the condition's.
std::vector<std::string> run_overrides(const SweepPlan& plan, const PlannedRun& run);

// The arguments after the program name of the `dsmcl run` that makes this
// run's folder at `out_dir`: run SCENARIO --seed S --set ... --out DIR --quiet.
std::vector<std::string> run_arguments(const SweepPlan& plan, const PlannedRun& run, const std::string& out_dir,
                                       bool overwrite);

// DIR/sweep.json: the scenario, the fixed overrides, the varied keys and
// values, the seeds, the conditions and every run folder, in plan order. The
// text depends on the plan only, so every shard writes the same file.
std::string sweep_json(const SweepPlan& plan);
// Reads a sweep.json back; throws world::InputError naming the file and key.
SweepPlan read_sweep_json(const std::string& path);

// A Slurm job array whose task k runs `dsmcl sweep ... --shard k/tasks` in
// work_dir; its output goes to DIR/logs/slurm-<job>_<task>.out (DIR/logs
// must exist when it is submitted: Slurm does not create it).
struct SlurmOptions {
  std::string dsmcl;                     // absolute path of the dsmcl binary
  std::string work_dir;                  // absolute: each task starts here, so the plan's relative paths hold
  std::string out_dir;                   // the sweep folder (relative to work_dir, or absolute)
  std::size_t tasks = 1;                 // array size = shard count
  int jobs_per_task = 1;                 // --jobs inside each task (and --cpus-per-task)
  std::vector<std::string> sbatch_lines; // extra "#SBATCH <line>" directives, e.g. "--time=02:00:00"
};
std::string slurm_script(const SweepPlan& plan, const SlurmOptions& options);

// Single-quoted for a POSIX shell.
std::string shell_quote(const std::string& s);

}  // namespace experiments
