// Filter-level accuracy on the office driver (issue 7, "Accuracy"): tracking
// and KLD. The 20-seed global and kidnap tests are in filter_slow_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace localization_test
