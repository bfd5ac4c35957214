#pragma once
// SIGINT and SIGTERM for the long commands (run, replay): the first one asks
// the run loop to stop after the measurement it is on (the run folder is then
// closed with "complete": false and every metrics row written so far); a
// second SIGINT ends the process at once (exit 130; files under a temporary
// name stay so, summary.json still says incomplete).

#include <atomic>

#include "scenarios/runner.h"

namespace tools {

// Installs the handlers (once; later calls do nothing) and returns the flag
// the runner polls (scenarios::RunOptions::stop).
const std::atomic<bool>* install_interrupt_handlers();

// The signal that set the flag (SIGINT or SIGTERM), 0 while none came.
int interrupt_signal();

// For a run that stopped on a signal: one line on stderr (where the run
// folder is, how far it got) and the exit code, 128 + the signal's number.
int report_interrupted(const scenarios::RunResult& result);

}  // namespace tools
