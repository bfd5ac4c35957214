#include "experiments/workers.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <thread>
#include <vector>

extern char** environ;

namespace experiments {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_stop_signal(int sig) {
  if (!g_stop) g_stop = sig;  // the first signal names the exit code (128 + it)
}

// SIGINT and SIGTERM set g_stop (to the first one) while this lives; the old
// handlers come back after.
class StopSignals {
 public:
  StopSignals() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// Starts a child with stdin from /dev/null and stdout and stderr into the log. -1 on failure.
pid_t spawn(const Job& job) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  // The children get default signal handling, whatever this process set.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  posix_spawnattr_destroy(&attr);
  return rc == 0 ? pid : -1;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::vector<JobResult> run_jobs(const std::vector<Job>& jobs, const PoolOptions& o, int* stop_signal) {
  using clock = std::chrono::steady_clock;
  struct Running {
    std::size_t job;
    pid_t pid;
    clock::time_point start;
  };
  std::vector<JobResult> results(jobs.size());
  std::vector<Running> running;
  std::size_t next = 0;
  const std::size_t workers = std::max<std::size_t>(1, o.workers);
  StopSignals signals;
  bool forwarded = false, killed = false;
  clock::time_point forwarded_at;
  auto last_tick = clock::now();
  const auto finish = [&](std::size_t job, const JobResult& r) {
    results[job] = r;
    if (o.on_done) o.on_done(job, r);
  };
  while (next < jobs.size() || !running.empty()) {
    if (g_stop && !forwarded) {
      for (const Running& r : running) kill(r.pid, SIGTERM);
      forwarded = true;
      forwarded_at = clock::now();
    }
    // A child that outlives SIGTERM by 10 s is killed.
    if (forwarded && !killed && clock::now() - forwarded_at > std::chrono::seconds(10)) {
      for (const Running& r : running) kill(r.pid, SIGKILL);
      killed = true;
    }
    while (!g_stop && next < jobs.size() && running.size() < workers) {
      const std::size_t j = next++;
      const pid_t pid = spawn(jobs[j]);
      if (pid < 0) {
        finish(j, JobResult{127, 0.0, false, false});
        continue;
      }
      running.push_back({j, pid, clock::now()});
    }
    if (g_stop && running.empty()) break;
    bool reaped = false;
    for (std::size_t i = 0; i < running.size();) {
      int status = 0;
      const pid_t got = waitpid(running[i].pid, &status, WNOHANG);
      if (got == running[i].pid || (got < 0 && errno != EINTR)) {
        const double s = std::chrono::duration<double>(clock::now() - running[i].start).count();
        const std::size_t job = running[i].job;
        running.erase(running.begin() + static_cast<long>(i));
        finish(job, JobResult{got > 0 ? exit_code_of(status) : -1, s, true, g_stop != 0});
        reaped = true;
      } else {
        ++i;
      }
    }
    if (o.on_tick && std::chrono::duration<double>(clock::now() - last_tick).count() >= o.tick_s) {
      o.on_tick();
      last_tick = clock::now();
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (stop_signal) *stop_signal = static_cast<int>(g_stop);
  return results;
}

int run_capture(const std::vector<std::string>& args, std::string* output) {
  int fds[2];
  if (::pipe(fds) != 0) return 127;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (output) *output = out;
  if (rc != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return exit_code_of(status);
}

std::string last_line(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line)) {
    // A progress line redrawn with '\r': its last state.
    const auto cr = line.find_last_of('\r');
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

std::string format_duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char b[32];
  if (s >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(b, sizeof b, "%ld:%02ld", s / 60, s % 60);
  return b;
}

std::string progress_text(std::size_t done, std::size_t total, std::size_t failed, double elapsed_s,
                          std::size_t finished_here, std::size_t left, bool bar) {
  const std::string eta =
      finished_here == 0 ? "--" : format_duration(elapsed_s / static_cast<double>(finished_here) * static_cast<double>(left));
  std::string s;
  if (bar) {
    constexpr int kWidth = 28;
    const int filled = total == 0 ? kWidth : static_cast<int>(kWidth * done / total);
    s = "[" + std::string(static_cast<std::size_t>(filled), '#') + std::string(static_cast<std::size_t>(kWidth - filled), '.') + "]  ";
  } else {
    s = "sweep: ";
  }
  s += std::to_string(done) + "/" + std::to_string(total) + " runs";
  if (failed) s += ", " + std::to_string(failed) + " failed";
  s += (bar ? "  " : ", ") + std::string("elapsed ") + format_duration(elapsed_s) + (bar ? "  " : ", ") + "ETA " + eta;
  return s;
}

}  // namespace experiments
