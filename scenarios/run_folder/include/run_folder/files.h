#pragma once
// The names of a run folder's files (DESIGN.md "Run folder"): a contract
// with every reader of run folders (dsmcl plot, scripts, users), so each is
// spelled once, here.

#include <string>

namespace run_folder {

inline constexpr const char* kSummaryJson = "summary.json";  // summary_json.h
inline constexpr const char* kTimingJson = "timing.json";    // timing_json.h
inline constexpr const char* kMetricsCsv = "metrics.csv";    // metrics_csv.h
inline constexpr const char* kEventsCsv = "events.csv";      // events_csv.h
inline constexpr const char* kSnapshotsDir = "snapshots";
inline constexpr const char* kFramesDir = "frames";
// A stream is written under its name plus this and renamed when the run ends.
inline constexpr const char* kPartialSuffix = ".partial";

// trajectory_<localizer>.tum (trajectory_tum.h).
inline std::string trajectory_file(const std::string& localizer) { return "trajectory_" + localizer + ".tum"; }

}  // namespace run_folder
