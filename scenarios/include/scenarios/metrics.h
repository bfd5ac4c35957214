#pragma once
// Per-scan metrics and the run summary computed from them (issue 4's
// contract: converged = position error below 0.3 m from then on to the end of
// the run or to the next kidnap; times counted from the start of the run).

#include <optional>
#include <string>
#include <vector>

#include "world/distance_field.h"
#include "world/measurements.h"
#include "world/pose2.h"

namespace scenarios {

// One metrics.csv row (one localizer, one laser scan).
struct MetricsRow {
  double t = 0.0;  // seconds since the start of the run
  world::Pose2 truth, estimate;
  double error_m = 0.0;          // |estimate - truth| position
  double error_theta_deg = 0.0;  // |heading difference|
  double sample_error_m = 0.0;   // the paper's: mean distance of all samples from the truth
  std::size_t particles = 0;
  double neff = 0.0;
  double position_sd_m = 0.0;      // sqrt(var x + var y) of the heaviest cluster (the estimate), not of all particles
  double beams_within_10cm = 0.0;  // share of the scan's beams ending within 0.1 m of a map obstacle, at the estimate
};

struct Recovery {
  double kidnap_at_s = 0.0;
  std::optional<double> recovered_at_s;  // time (from the start) it converged again
};

struct LocalizerSummary {
  std::optional<double> converged_at_s;
  double final_error_m = 0.0;
  std::optional<double> rmse_after_convergence_m;
  std::optional<double> heading_rmse_after_convergence_deg;
  double mean_particles = 0.0;
  std::vector<Recovery> recoveries;  // one per kidnap
  // Filled by the runner (not by summarize): cost of the filter and the
  // reference-free fit of the scans to the map.
  std::optional<double> ms_per_update;         // wall ms per filter update (motion + sensor + resampling)
  std::optional<double> ns_per_particle_beam;  // wall ns per particle per beam used
  // Share of valid beams ending within 0.1 m of an occupied cell, cast from the
  // estimate at each scan (a fit that needs no reference pose; see FitFigures).
  std::optional<double> beams_within_10cm;            // mean over the scans from confident_from_s on
  std::optional<double> beams_within_10cm_whole_run;  // mean over every scan
  std::optional<double> confident_from_s;             // reference-free convergence time
  // Camera observations the filter weighed (camera_detections).
  std::size_t detections_applied = 0;       // positive: a camera saw the robot
  std::size_t negative_frames_applied = 0;  // negative: a camera that is on saw nothing
  std::optional<double> first_detection_s;  // seconds from the start, of the first one applied
  std::size_t detection_resets = 0;         // detections the belief could not explain: sensor resetting
};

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

constexpr double kConvergedBelowM = 0.3;

// `kidnaps_s` split the run into segments; in each, convergence is the first
// row from which every later row of the segment is below the threshold,
// except lone rows above it between two below (one update's jump).
LocalizerSummary summarize(const std::vector<MetricsRow>& rows, const std::vector<double>& kidnaps_s,
                           double threshold_m = kConvergedBelowM);

}  // namespace scenarios
