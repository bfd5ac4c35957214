// The reference-free fit of `dsmcl replay` (scenarios/metrics.h): beams
// within 10 cm of the map at the estimate, and its figures after
// convergence and over the whole run.

#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/metrics.h"
#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace {

// A free 2 m x 2 m grid at 5 cm with one occupied column, cells 20 (x 1.00-1.05 m).
world::DistanceField wall_field() {
  world::OccupancyGrid g(40, 40, 0.05, {0.0, 0.0}, world::OccupancyGrid::kFree);
  for (int r = 0; r < 40; ++r) g.set(20, r, world::OccupancyGrid::kOccupied);
  return world::DistanceField(g, 1.0);
}

// Beams all along the sensor's +x; the sensor 0.1 m ahead of the robot.
world::LaserScan scan_along_x(const std::vector<float>& ranges) {
  world::LaserScan s;
  s.ranges = ranges;
  s.angle_min = 0.0;
  s.angle_increment = 0.0;
  s.range_min = 0.02;
  s.range_max = 5.0;
  s.sensor_pose = world::Pose2(0.1, 0.0, 0.0);
  return s;
}

TEST(BeamsWithin10cm, CountsValidBeamsFromTheSensorPoseUpToTwoCells) {
  const world::DistanceField field = wall_field();
  const world::Pose2 robot(0.4125, 1.0125, 0.0);  // sensor at x = 0.5125
  // End points at x 1.025 (the wall cell), 0.925 (2 cells = 0.10 m: counts),
  // 0.875 (0.15 m: does not); 5.0 (no return) and 0.01 (< range_min) are not beams.
  const world::LaserScan s = scan_along_x({0.5125f, 0.4125f, 0.3625f, 5.0f, 0.01f});
  EXPECT_DOUBLE_EQ(scenarios::beams_within_10cm(field, s, robot), 2.0 / 3.0);
  // Without the laser offset every end point is 2 cells short: only the first counts.
  world::LaserScan at_base = s;
  at_base.sensor_pose = world::Pose2();
  EXPECT_DOUBLE_EQ(scenarios::beams_within_10cm(field, at_base, robot), 1.0 / 3.0);
  EXPECT_TRUE(std::isnan(scenarios::beams_within_10cm(field, scan_along_x({5.0f, 0.0f}), robot)));
}

TEST(FitFigures, AfterConvergenceCountsFromTheStartOfTheLastConfidentStretch) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const std::vector<double> fit = {0.2, 0.9, NAN, 0.9, 0.8, 1.0};
  // Confident at 1 s, lost at 2 s, confident from 3 s to the end.
  const scenarios::FitFigures f = scenarios::summarize_fit(t, fit, {false, true, false, true, true, true});
  ASSERT_TRUE(f.confident_from_s && f.after_convergence && f.whole_run);
  EXPECT_DOUBLE_EQ(*f.confident_from_s, 3.0);
  EXPECT_DOUBLE_EQ(*f.after_convergence, 0.9);
  EXPECT_DOUBLE_EQ(*f.whole_run, (0.2 + 0.9 + 0.9 + 0.8 + 1.0) / 5);  // the NaN scan is skipped
}

TEST(FitFigures, NotConfidentAtTheEndMeansNotConverged) {
  const scenarios::FitFigures f = scenarios::summarize_fit({0, 1}, {0.9, 0.5}, {true, false});
  EXPECT_FALSE(f.confident_from_s);
  EXPECT_FALSE(f.after_convergence);
  ASSERT_TRUE(f.whole_run);
  EXPECT_DOUBLE_EQ(*f.whole_run, 0.7);
}

}  // namespace
