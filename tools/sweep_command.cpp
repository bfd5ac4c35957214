// `dsmcl sweep`: a scenario's conditions (--vary) x seeds, one run folder
// each, on worker processes (child `dsmcl run`s); resumable; one shard of
// it (--shard i/n); or a Slurm job array of shards (--slurm, --submit).
// The plan, sweep.json and the Slurm script: experiments/sweep_plan.h; the
// workers and the progress line: experiments/workers.h.

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "commands.h"
#include "experiments/run_folder.h"
#include "experiments/sweep_plan.h"
#include "experiments/workers.h"
#include "scenarios/scenario.h"
#include "world/atomic_file.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace tools {
namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Loads every condition once (the first seed) so a bad --set or --vary value
// is refused before anything is written; returns the scenario's name.
std::string check_conditions(const experiments::SweepPlan& plan) {
  std::string name;
  for (std::size_t c = 0; c < plan.conditions.size(); ++c) {
    scenarios::LoadOptions lo;
    lo.overrides = experiments::run_overrides(plan, {c, plan.seeds.front(), "", ""});
    lo.seed = plan.seeds.front();
    lo.calibration_file = plan.calibration;
    name = scenarios::load_scenario(plan.scenario_file, lo).name;
  }
  return name;
}

// Whether `dir` holds anything but sweep.json's temporary files.
bool holds_other_files(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return false;
  if (!fs::is_directory(dir, ec)) return true;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind("sweep.json.tmp.", 0) != 0) return true;
  return false;
}

// Compares the plan with the sweep.json already in the folder; throws when they differ.
void check_same_plan(const fs::path& json, experiments::SweepPlan& plan) {
  std::error_code ec;
  const experiments::SweepPlan old = experiments::read_sweep_json(json.string());
  // The scenario may be named by another path to the same file (another working folder).
  if (old.scenario_file != plan.scenario_file && fs::equivalent(old.scenario_file, plan.scenario_file, ec))
    plan.scenario_file = old.scenario_file;
  if (read_file(json) != experiments::sweep_json(plan))
    throw world::InputError(json.string(), 0, "",
                            "a different sweep (scenario, --set, --vary, --seeds or --calibration) was run into this "
                            "folder: use another --out");
}

// DIR must be new, empty, or this very sweep's folder (its sweep.json says
// the same plan: a rerun or another shard). Writes sweep.json when absent.
// Shards started at once on a new folder (a job array) all write the same
// sweep.json, each atomically; each then checks the one that won.
void prepare_sweep_dir(const std::string& dir, experiments::SweepPlan& plan) {
  const fs::path json = fs::path(dir) / "sweep.json";
  std::error_code ec;
  if (!fs::exists(json, ec)) {
    if (holds_other_files(dir) && !fs::exists(json, ec))  // (another shard may have written it meanwhile)
      throw world::InputError(dir, 0, "", "exists and is not a sweep folder (no sweep.json): use another --out");
    if (!fs::exists(json, ec)) {
      fs::create_directories(dir);
      world::write_file_atomically(json.string(), experiments::sweep_json(plan));
    }
  }
  check_same_plan(json, plan);
}

std::string this_program() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's path (/proc/self/exe): " + ec.message());
  return p.string();
}

int write_slurm(const SweepCommandOptions& o, const experiments::SweepPlan& plan) {
  experiments::SlurmOptions so;
  so.dsmcl = this_program();
  so.work_dir = fs::current_path().string();
  so.out_dir = o.out_dir;
  so.tasks = o.tasks > 0 ? static_cast<std::size_t>(o.tasks) : std::min<std::size_t>(plan.runs.size(), 1000);
  so.tasks = std::min(so.tasks, plan.runs.size());
  so.jobs_per_task = o.jobs > 0 ? o.jobs : 1;
  so.sbatch_lines = o.sbatch;
  fs::create_directories(fs::path(o.out_dir) / "logs");
  const std::string script = (fs::path(o.out_dir) / "sweep.slurm").string();
  world::write_file_atomically(script, experiments::slurm_script(plan, so));
  ::chmod(script.c_str(), 0755);
  std::printf("dsmcl sweep: %s, %zu runs -> Slurm job array of %zu tasks: %s\n", plan.scenario_name.c_str(),
              plan.runs.size(), so.tasks, script.c_str());
  if (!o.submit) {
    std::printf("submit with: sbatch %s\nmerge when done: dsmcl plot %s --out figure.png\n",
                experiments::shell_quote(script).c_str(), experiments::shell_quote(o.out_dir).c_str());
    return 0;
  }
  std::string out;
  const int rc = experiments::run_capture({"sbatch", "--parsable", script}, &out);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (rc == 127) {
    std::fprintf(stderr, "dsmcl sweep: cannot run sbatch (is slurm-client installed?); the script is %s\n", script.c_str());
    return 1;
  }
  if (rc != 0) {
    std::fprintf(stderr, "dsmcl sweep: sbatch failed (exit %d): %s\n", rc, out.c_str());
    return 1;
  }
  std::printf("submitted: job %s\nmerge when done: dsmcl plot %s --out figure.png\n", out.c_str(),
              experiments::shell_quote(o.out_dir).c_str());
  return 0;
}

}  // namespace

int run_sweep_command(const SweepCommandOptions& o) {
  const std::vector<std::uint64_t> seeds = experiments::parse_seeds(o.seeds);
  std::vector<experiments::Vary> vary;
  for (const std::string& v : o.vary) vary.push_back(experiments::parse_vary(v));
  experiments::Shard shard;
  if (!o.shard.empty()) shard = experiments::parse_shard(o.shard);
  if (o.jobs < 0) throw world::InputError("--jobs", 0, "", "expected a number of workers >= 1 (0: one per core)");
  if (o.tasks < 0) throw world::InputError("--tasks", 0, "", "expected a number of array tasks >= 1");
  if ((o.submit || o.tasks > 0 || !o.sbatch.empty()) && !o.slurm)
    throw world::InputError("--slurm", 0, "", "--submit, --tasks and --sbatch go with --slurm");
  if (o.slurm && !o.shard.empty())
    throw world::InputError("--shard", 0, "", "not with --slurm: each array task runs its own shard");
  if (o.out_dir.empty()) throw world::InputError("--out", 0, "", "expected a sweep folder");

  experiments::SweepPlan plan = experiments::make_plan(o.scenario, "", o.sets, o.calibration, vary, seeds);
  plan.scenario_name = check_conditions(plan);
  prepare_sweep_dir(o.out_dir, plan);
  if (o.slurm) return write_slurm(o, plan);

  // This shard's runs, less those already complete (an earlier, interrupted sweep).
  const std::vector<std::size_t> mine = experiments::shard_runs(plan, shard);
  std::vector<experiments::Job> jobs;
  std::vector<std::size_t> job_run;
  const std::string program = this_program();
  for (std::size_t i : mine) {
    const experiments::PlannedRun& r = plan.runs[i];
    const fs::path folder = fs::path(o.out_dir) / r.folder;
    if (experiments::run_complete(folder.string())) continue;
    const fs::path log = fs::path(o.out_dir) / r.log;
    fs::create_directories(log.parent_path());
    fs::create_directories(folder.parent_path());
    std::error_code ec;
    const bool exists = fs::exists(folder, ec);  // an unfinished run: `dsmcl run --overwrite` replaces it
    experiments::Job job;
    job.argv = experiments::run_arguments(plan, r, folder.string(), exists);
    job.argv.insert(job.argv.begin(), program);
    job.log_file = log.string();
    jobs.push_back(std::move(job));
    job_run.push_back(i);
  }
  const std::size_t workers =
      o.jobs > 0 ? static_cast<std::size_t>(o.jobs) : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t total = mine.size(), skipped = total - jobs.size();
  std::printf("dsmcl sweep: %s, %zu condition%s x %zu seed%s = %zu runs", plan.scenario_name.c_str(),
              plan.conditions.size(), plan.conditions.size() == 1 ? "" : "s", plan.seeds.size(),
              plan.seeds.size() == 1 ? "" : "s", plan.runs.size());
  if (shard.count > 1) std::printf(" (shard %zu/%zu: %zu)", shard.index, shard.count, total);
  const std::size_t used = std::min(workers, std::max<std::size_t>(jobs.size(), 1));
  std::printf(", %zu already complete, %zu to run on %zu worker%s -> %s\n", skipped, jobs.size(), used,
              used == 1 ? "" : "s", o.out_dir.c_str());
  std::fflush(stdout);

  const bool tty = ::isatty(2) == 1;
  const auto start = std::chrono::steady_clock::now();
  std::size_t finished = 0, failed = 0;
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const auto progress = [&] {
    return experiments::progress_text(skipped + finished, total, failed, elapsed(), finished, jobs.size() - finished, tty);
  };
  experiments::PoolOptions po;
  po.workers = workers;
  po.on_done = [&](std::size_t j, const experiments::JobResult& r) {
    ++finished;
    const experiments::PlannedRun& run = plan.runs[job_run[j]];
    const bool ok = r.exit_code == 0 && experiments::run_complete((fs::path(o.out_dir) / run.folder).string());
    if (tty) std::fprintf(stderr, "\r\033[K");
    if (!ok && r.stopped) {  // ended by the interrupt: unfinished, not failed; the rerun does it
      --finished;
    } else if (!ok) {
      ++failed;
      const std::string why = r.started ? experiments::last_line(jobs[j].log_file) : "could not start " + program;
      std::fprintf(stderr, "sweep: FAILED %s (exit %d): %s [log: %s]\n", run.folder.c_str(), r.exit_code, why.c_str(),
                   jobs[j].log_file.c_str());
    }
    if (tty) std::fprintf(stderr, "%s", progress().c_str());
    else std::fprintf(stderr, "%s  (%s, %.1f s)\n", progress().c_str(), run.folder.c_str(), r.seconds);
    std::fflush(stderr);
  };
  if (tty) {
    po.on_tick = [&] {
      std::fprintf(stderr, "\r\033[K%s", progress().c_str());
      std::fflush(stderr);
    };
    po.tick_s = 1.0;
    po.on_tick();
  }
  int stop_signal = 0;
  experiments::run_jobs(jobs, po, &stop_signal);
  if (tty) std::fprintf(stderr, "\n");

  const std::size_t complete = skipped + finished - failed;
  if (stop_signal) {
    std::fprintf(stderr, "sweep: interrupted by %s with %zu of %zu runs complete: the same command resumes it\n",
                 stop_signal == SIGTERM ? "SIGTERM" : "SIGINT", complete, total);
    return 128 + stop_signal;  // 130 for SIGINT, 143 for SIGTERM, as run and replay
  }
  if (failed) {
    std::fprintf(stderr, "sweep: %zu of %zu runs failed (their logs are named above): the same command retries them\n",
                 failed, total);
    return 1;
  }
  std::printf("sweep: %zu runs complete in %s (%zu run now in %s, %zu were complete); merge with: dsmcl plot %s --out "
              "figure.png\n",
              complete, o.out_dir.c_str(), finished, experiments::format_duration(elapsed()).c_str(), skipped,
              experiments::shell_quote(o.out_dir).c_str());
  return 0;
}

Command sweep_command() {
  auto o = std::make_shared<SweepCommandOptions>();
  Command c("sweep", "Run a scenario over seeds and varied keys, one run folder each, on worker processes",
            [o] { return run_sweep_command(*o); });
  c.example("dsmcl sweep scenarios/office_tracking.yaml --seeds 1-4 --set duration=20 --out sweeps/tracking");
  c.option("scenario", o->scenario, "Scenario YAML").required();
  c.option("--seeds", o->seeds, "Seeds: 1-20, 1,3,5 or 1-5,10").required();
  c.option("--vary", o->vary, "key.path=v1,v2,...: one condition per value (repeatable: every combination)");
  c.option("--set", o->sets, "Override a scenario key in every run: key.path=value (repeatable)");
  c.option("--calibration", o->calibration, "Calibration file (dsmcl calibrate) for every run");
  c.option("--out", o->out_dir, "Sweep folder (sweep.json, <condition>/seed<S>/, logs/)").required();
  c.option("--jobs", o->jobs, "Worker processes (0: one per core; with --slurm: per array task, default 1)");
  c.option("--shard", o->shard, "Run only slice i of n (i/n, 0 <= i < n): every n-th run from the i-th");
  c.flag("--slurm", o->slurm, "Write DIR/sweep.slurm, a Slurm job array whose task k runs shard k, instead of running");
  c.flag("--submit", o->submit, "With --slurm: submit it with sbatch");
  c.option("--tasks", o->tasks, "With --slurm: array tasks (shards); default one per run, at most 1000");
  c.option("--sbatch", o->sbatch, "With --slurm: an #SBATCH directive for the script, e.g. --sbatch=--time=2:00:00 (repeatable)");
  return c;
}

}  // namespace tools
