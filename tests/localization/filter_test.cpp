// Filter-level accuracy on the office driver (issue 7, "Accuracy"): tracking
// and KLD. The 20-seed global and kidnap tests are in filter_slow_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "filter_runs.h"

namespace localization_test {
namespace {

TEST(Filter, TrackingRmseWithin5cmAnd1Degree) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    RunOptions o;
    o.duration = 60.0;  // a third of the loop: two rooms, doors and the corridor
    const RunRecord r = run_office(localization::MclConfig{}, seed, o);
    double sum_position = 0.0, sum_heading = 0.0;
    for (std::size_t i = 0; i < r.time.size(); ++i) {
      sum_position += r.position_error[i] * r.position_error[i];
      sum_heading += r.heading_error[i] * r.heading_error[i];
    }
    const double n = static_cast<double>(r.time.size());
    EXPECT_LE(std::sqrt(sum_position / n), 0.05) << "seed " << seed;
    EXPECT_LE(std::sqrt(sum_heading / n), M_PI / 180.0) << "seed " << seed;
  }
}

TEST(Filter, KldCountFallsFromMaximumToNearItsFloorWhileTracking) {
  RunOptions o;
  o.global = true;
  o.duration = 30.0;
  const localization::MclConfig config;
  const RunRecord r = run_office(config, 5, o);
  EXPECT_EQ(r.particles.front(), config.max_particles);
  const std::optional<double> since = converged_since(r, 0.3, 0.0);
  ASSERT_TRUE(since.has_value());
  for (std::size_t i = 0; i < r.time.size(); ++i)
    if (r.time[i] > *since + 2.0) {
      ASSERT_LT(r.particles[i], 2 * config.min_particles) << "at t = " << r.time[i];
    }
}


// Odometry that lies (issue 16): 4 s of sign-flipped odometry while the
// robot drives and turns through the first room. The odometry check keeps
// the track (the laser's own motion replaces the reported one); without it
// the filter follows the odometry off the robot.
TEST(Filter, SignFlippedOdometryIsOverruledByTheLaser) {
  for (std::uint64_t seed : {1u, 2u}) {
    RunOptions o;
    o.duration = 20.0;
    o.flip_from = 8.0;
    o.flip_to = 12.0;
    localization::MclConfig with_check;
    const RunRecord r = run_office(with_check, seed, o);
    localization::MclConfig without_check;
    without_check.odometry_check.enabled = false;
    const RunRecord plain = run_office(without_check, seed, o);
    double worst = 0.0, worst_plain = 0.0;
    for (std::size_t i = 0; i < r.time.size(); ++i) worst = std::max(worst, r.position_error[i]);
    for (std::size_t i = 0; i < plain.time.size(); ++i) worst_plain = std::max(worst_plain, plain.position_error[i]);
    std::printf("[ figures  ] seed %d: worst error %.3f m with the check (%zu updates from the laser), %.3f m without\n",
                static_cast<int>(seed), worst, r.odometry_rejections, worst_plain);
    // Between updates the estimate follows the odometry since the last one:
    // up to update_min_d (0.15 m) reported the wrong way is 0.3 m off.
    EXPECT_LT(worst, 0.3 + 0.15) << "seed " << seed;
    EXPECT_GT(r.odometry_rejections, 0u) << "seed " << seed;
    EXPECT_GT(worst_plain, 0.5) << "seed " << seed << ": the flip must matter for the test to mean anything";
  }
}

}  // namespace
}  // namespace localization_test
