#pragma once
// Per-scan metrics and the run summary computed from them (issue 4's
// contract: converged = position error below 0.3 m from then on to the end of
// the run or to the next kidnap; times counted from the start of the run).

#include <optional>
#include <string>
#include <vector>

#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "world/distance_field.h"
#include "world/measurements.h"
#include "world/pose2.h"

namespace scenarios {

// The rows and figures of the run folder's files (scenarios/run_folder:
// metrics_csv.h, summary_json.h), under the names the runner uses.
using run_folder::LocalizerSummary;
using run_folder::MetricsRow;
using run_folder::Recovery;

// Share of the scan's valid beams (range_min < r < range_max) whose end
// point, cast from `pose` through the scan's sensor_pose, lies in a cell
// within 0.1 m of an occupied cell centre; NaN when no beam is valid.
double beams_within_10cm(const world::DistanceField& field, const world::LaserScan& scan, const world::Pose2& pose);

// Reference-free convergence for logs without ground truth: the first scan
// from which the estimate stays confident (position standard deviation below
// 0.3 m) at every later scan of the run.
struct FitFigures {
  std::optional<double> confident_from_s;
  std::optional<double> after_convergence;  // mean fit from confident_from_s on
  std::optional<double> whole_run;          // mean fit over all scans
};

// `t`, `fit` (NaN: a scan with no valid beam, skipped) and `confident`: one
// entry per scan, in time order.
FitFigures summarize_fit(const std::vector<double>& t, const std::vector<double>& fit,
                         const std::vector<bool>& confident);

using run_folder::kConvergedBelowM;

// `kidnaps_s` split the run into segments; in each, convergence is the first
// row from which every later row of the segment is below the threshold,
// except lone rows above it between two below (one update's jump).
LocalizerSummary summarize(const std::vector<MetricsRow>& rows, const std::vector<double>& kidnaps_s,
                           double threshold_m = kConvergedBelowM);

}  // namespace scenarios
