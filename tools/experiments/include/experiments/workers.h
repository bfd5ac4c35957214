#pragma once
// Running a sweep's runs: each in a child process of its own (a crash or a
// bad run ends that run only; each run is exactly the `dsmcl run` a user
// would type, so its folder is the same bit for bit), at most N at a time,
// with a progress line.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace experiments {

struct Job {
  std::vector<std::string> argv;  // argv[0]: the program, an absolute path
  std::string log_file;           // the child's stdout and stderr (created, truncated); its folder must exist
};

struct JobResult {
  int exit_code = -1;   // the child's exit status; 128 + signal when a signal ended it
  double seconds = 0.0; // wall time
  bool started = false; // false: never started (interrupted before its turn) or could not be spawned
  bool stopped = false; // it ended after SIGINT or SIGTERM reached the pool (a Ctrl-C reaches the children too)
};

struct PoolOptions {
  std::size_t workers = 1;
  // Called in this process as each job ends, in the order they end.
  std::function<void(std::size_t job, const JobResult&)> on_done;
  // Called about every `tick_s` seconds while jobs run (a progress bar's redraw).
  std::function<void()> on_tick;
  double tick_s = 0.5;
};

// Runs every job; returns their results in job order. SIGINT or SIGTERM to
// this process stops it starting new jobs and passes SIGTERM on to the
// running children; `stop_signal` then says which came first (SIGINT or
// SIGTERM; 0 when none did; jobs never started have started == false). The
// signal handlers are restored on return.
std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, const PoolOptions& options, int* stop_signal = nullptr);

// Runs argv (argv[0] looked up in PATH) to its end with stdin from
// /dev/null; its stdout and stderr into *output. Returns its exit code
// (127: could not start it).
int run_capture(const std::vector<std::string>& argv, std::string* output);

// The last non-empty line of a file (a failed run's reason), "" if none.
std::string last_line(const std::string& file);

// One progress report. On a terminal (bar = true), a bar that one '\r'
// redraws:  "[#######.............]  12/40 runs  2 failed  elapsed 1:02  ETA 2:30";
// otherwise a plain line. ETA from the runs finished in this session
// (skipped runs do not count): "--" before the first.
std::string progress_text(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s,
                          std::size_t finished_here, std::size_t left, bool bar);
std::string format_duration(double seconds);  // 0:07, 12:03, 1:02:03

}  // namespace experiments
