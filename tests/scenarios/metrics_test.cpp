#include "scenarios/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

using scenarios::MetricsRow;
using scenarios::summarize;

namespace {
std::vector<MetricsRow> rows_from(const std::vector<double>& errors, double dt = 1.0) {
  std::vector<MetricsRow> rows;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    MetricsRow r;
    r.t = dt * i;
    r.error_m = errors[i];
    r.error_theta_deg = 2.0 * errors[i];
    r.particles = 100 * (i + 1);
    rows.push_back(r);
  }
  return rows;
}
}  // namespace

TEST(Summarize, ConvergedIsTheStartOfTheLastLowStretch) {
  // Dips below 0.3 at t=1 but comes back up for two rows: converged at t=4.
  const auto s = summarize(rows_from({2.0, 0.2, 0.5, 0.6, 0.1, 0.2, 0.1}), {});
  ASSERT_TRUE(s.converged_at_s.has_value());
  EXPECT_DOUBLE_EQ(*s.converged_at_s, 4.0);
  EXPECT_NEAR(*s.rmse_after_convergence_m, std::sqrt((0.01 + 0.04 + 0.01) / 3.0), 1e-12);
  EXPECT_NEAR(*s.heading_rmse_after_convergence_deg, 2.0 * std::sqrt((0.01 + 0.04 + 0.01) / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.final_error_m, 0.1);
  EXPECT_DOUBLE_EQ(s.mean_particles, 400.0);
}

TEST(Summarize, ALoneRowAboveTheThresholdDoesNotEndTheStretch) {
  // One estimate off for one update at t=3: still converged at t=1, and the
  // row counts in the RMSE.
  const auto s = summarize(rows_from({2.0, 0.1, 0.1, 0.5, 0.1, 0.1}), {});
  ASSERT_TRUE(s.converged_at_s.has_value());
  EXPECT_DOUBLE_EQ(*s.converged_at_s, 1.0);
  EXPECT_NEAR(*s.rmse_after_convergence_m, std::sqrt((4 * 0.01 + 0.25) / 5.0), 1e-12);
  // The last row above it is not lone: no later row shows the filter back.
  EXPECT_FALSE(summarize(rows_from({2.0, 0.1, 0.1, 0.5}), {}).converged_at_s.has_value());
  // Nor is the first: no earlier row of the segment was below.
  EXPECT_DOUBLE_EQ(*summarize(rows_from({0.5, 0.1, 0.1}), {}).converged_at_s, 1.0);
}

TEST(Summarize, NeverConverged) {
  const auto s = summarize(rows_from({2.0, 0.1, 0.4}), {});
  EXPECT_FALSE(s.converged_at_s.has_value());
  EXPECT_FALSE(s.rmse_after_convergence_m.has_value());
  EXPECT_TRUE(summarize({}, {}).recoveries.empty());
}

TEST(Summarize, KidnapStartsANewSegment) {
  // Converged at 1, kidnapped at 3 (error jumps), recovered at 5.
  const auto s = summarize(rows_from({1.0, 0.1, 0.1, 3.0, 2.0, 0.2, 0.1}), {3.0});
  ASSERT_TRUE(s.converged_at_s.has_value());
  EXPECT_DOUBLE_EQ(*s.converged_at_s, 1.0);
  ASSERT_EQ(s.recoveries.size(), 1u);
  EXPECT_DOUBLE_EQ(s.recoveries[0].kidnap_at_s, 3.0);
  ASSERT_TRUE(s.recoveries[0].recovered_at_s.has_value());
  EXPECT_DOUBLE_EQ(*s.recoveries[0].recovered_at_s, 5.0);
}
