#pragma once
// Runs an Mcl on the office driver and records its errors per scan, for the
// filter-level accuracy tests.

#include <cstdint>
#include <optional>
#include <vector>

#include "localization/mcl.h"
#include "office_driver.h"

namespace localization_test {

struct RunOptions {
  double duration = 30.0;                  // seconds
  std::size_t start_waypoint = 0;
  bool global = false;                     // global init; else a Gaussian around the true start
  std::optional<double> kidnap_time;       // seconds
  std::size_t kidnap_waypoint = 0;
  // Odometry that lies: each increment reported reversed, (-dx, -dy,
  // -dtheta), for readings with flip_from <= time < flip_to (seconds).
  double flip_from = 0.0, flip_to = 0.0;
  DriverOptions driver;
};

struct RunRecord {
  std::vector<double> time;            // s, per scan
  std::vector<double> position_error;  // m, estimate vs truth
  std::vector<double> heading_error;   // rad, absolute
  std::vector<std::size_t> particles;  // count after the scan
  std::size_t odometry_rejections = 0;  // Mcl::odometry_rejection_count() at the end
};

RunRecord run_office(const localization::MclConfig& config, std::uint64_t seed, const RunOptions& options);

// First time from which the position error stays below `threshold` until the
// end of the record, looking only at times >= from; nothing when never.
std::optional<double> converged_since(const RunRecord& r, double threshold, double from);

}  // namespace localization_test
