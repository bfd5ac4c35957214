#include "interrupt.h"

#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace tools {
namespace {

std::atomic<bool> stop_requested{false};
volatile std::sig_atomic_t first_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_signal(int sig) {
  if (first_signal != 0) {
    // The second signal: no clean-up, end now. Only async-signal-safe calls here.
    static const char msg[] = "\ndsmcl: second signal, stopping at once (run folder left incomplete)\n";
    [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, msg, sizeof msg - 1);
    _exit(128 + sig);
  }
  first_signal = sig;
  stop_requested.store(true);
  static const char msg[] = "\ndsmcl: stopping after this measurement (again to stop at once)\n";
  [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, msg, sizeof msg - 1);
}

}  // namespace

const std::atomic<bool>* install_interrupt_handlers() {
  static const bool installed = [] {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // a write interrupted by the signal goes on
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    return true;
  }();
  (void)installed;
  return &stop_requested;
}

int interrupt_signal() { return first_signal; }

int report_interrupted(const scenarios::RunResult& r) {
  const int sig = first_signal != 0 ? static_cast<int>(first_signal) : SIGINT;
  std::fprintf(stderr,
               "dsmcl: stopped by %s after %.1f s: %s is marked incomplete (\"complete\": false) and holds "
               "the %zu scans recorded\n",
               sig == SIGTERM ? "SIGTERM" : "SIGINT", r.sim_seconds, r.out_dir.c_str(), r.laser_scans);
  return 128 + sig;
}

}  // namespace tools
