// Occupancy mapping with known poses on hand-made beams and scans.

#include "world/mapping.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

// A 10 x 3 grid of 1 m cells from (0, 0).
world::HitMissGrid strip() { return world::HitMissGrid(10, 3, 1.0, {0.0, 0.0}); }

TEST(HitMissGrid, BeamMissesTheCellsItCrossesAndHitsItsEnd) {
  world::HitMissGrid g = strip();
  g.add_beam({0.5, 1.5}, 0.0, 4.0, true);  // ends at (4.5, 1.5)
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(g.misses(c, 1), 1u) << c;
    EXPECT_EQ(g.hits(c, 1), 0u) << c;
  }
  EXPECT_EQ(g.hits(4, 1), 1u);
  EXPECT_EQ(g.misses(4, 1), 0u);
  EXPECT_EQ(g.misses(5, 1) + g.hits(5, 1) + g.misses(0, 0) + g.misses(0, 2), 0u);
}

TEST(HitMissGrid, NoReturnBeamOnlyClears) {
  world::HitMissGrid g = strip();
  g.add_beam({0.5, 1.5}, 0.0, 2.2, false);  // ends in cell 2
  EXPECT_EQ(g.misses(2, 1), 1u);
  EXPECT_EQ(g.hits(2, 1), 0u);
  EXPECT_EQ(g.misses(3, 1), 0u);
}

TEST(HitMissGrid, DiagonalBeamVisitsEachCrossedCellOnce) {
  world::HitMissGrid g(4, 4, 1.0, {0.0, 0.0});
  // From (0.5, 0.3) to (3.5, 1.8), slope 1/2: y = 0.55 at x = 1, y = 1 at
  // x = 1.9, y = 1.05 at x = 2, y = 1.55 at x = 3.
  g.add_beam({0.5, 0.3}, std::atan2(1.5, 3.0), std::hypot(3.0, 1.5), true);
  for (const auto& [c, r] : {std::pair{0, 0}, {1, 0}, {1, 1}, {2, 1}}) EXPECT_EQ(g.misses(c, r), 1u) << c << "," << r;
  EXPECT_EQ(g.hits(3, 1), 1u);
  EXPECT_EQ(g.misses(2, 0) + g.misses(3, 0) + g.misses(0, 1) + g.misses(3, 1), 0u);
}

TEST(HitMissGrid, BeamsLeavingTheGridAreClipped) {
  world::HitMissGrid g = strip();
  g.add_beam({8.5, 1.5}, 0.0, 5.0, true);  // ends at x = 13.5, outside
  EXPECT_EQ(g.misses(8, 1), 1u);
  EXPECT_EQ(g.misses(9, 1), 1u);
  EXPECT_EQ(g.hits(9, 1), 0u);
}

TEST(HitMissGrid, LogOddsDecideOccupiedFreeUnknown) {
  world::HitMissGrid g = strip();
  // Cell (4, 1): one hit, three misses (0.85 - 1.2 < 0: free);
  // cell (5, 1): one hit, two misses (0.85 - 0.8 > 0: occupied).
  g.add_beam({0.5, 1.5}, 0.0, 4.0, true);
  g.add_beam({0.5, 1.5}, 0.0, 5.0, true);
  for (int i = 0; i < 2; ++i) g.add_beam({0.5, 1.5}, 0.0, 6.0, true);
  const world::MappingOptions o;
  const world::OccupancyGrid grid = g.to_occupancy_grid(o);
  EXPECT_EQ(g.hits(4, 1), 1u);
  EXPECT_EQ(g.misses(4, 1), 3u);  // 1 hit + 3 misses -> free
  EXPECT_EQ(grid.at(4, 1), world::OccupancyGrid::kFree);
  EXPECT_EQ(g.hits(5, 1), 1u);
  EXPECT_EQ(g.misses(5, 1), 2u);  // 1 hit + 2 misses -> occupied
  EXPECT_EQ(grid.at(5, 1), world::OccupancyGrid::kOccupied);
  EXPECT_EQ(grid.at(6, 1), world::OccupancyGrid::kOccupied);  // 2 hits
  EXPECT_EQ(grid.at(0, 1), world::OccupancyGrid::kFree);
  EXPECT_EQ(grid.at(7, 1), world::OccupancyGrid::kUnknown);  // never touched
}

// Distance from p along angle a to the inside of the square |x|, |y| <= h.
double range_in_square(const Eigen::Vector2d& p, double a, double h) {
  const double c = std::cos(a), s = std::sin(a);
  double t = 1e9;
  if (c > 1e-12) t = std::min(t, (h - p.x()) / c);
  if (c < -1e-12) t = std::min(t, (-h - p.x()) / c);
  if (s > 1e-12) t = std::min(t, (h - p.y()) / s);
  if (s < -1e-12) t = std::min(t, (-h - p.y()) / s);
  return t;
}

// A 360-beam scan in a square room, walls through the middle of the cells
// at +-2.025 m, from three poses.
TEST(BuildOccupancyMap, SquareRoomFromThreePoses) {
  const double h = 2.025;
  std::vector<world::PosedScan> scans;
  for (const world::Pose2& pose : {world::Pose2(0, 0, 0), world::Pose2(0.5, -0.5, 1.0), world::Pose2(-1, 1, -2.0)}) {
    world::LaserScan s;
    s.angle_min = -M_PI;
    s.angle_increment = M_PI / 180.0;
    s.range_max = 10.0;
    s.sensor_pose = world::Pose2(0.1, 0.0, 0.0);
    const world::Pose2 laser = pose.compose(s.sensor_pose);
    for (int i = 0; i < 360; ++i)
      s.ranges.push_back(static_cast<float>(range_in_square(laser.translation(), laser.theta + s.beam_angle(i), h)));
    scans.push_back({pose, s});
  }
  world::MappingOptions o;
  o.margin = 0.5;
  const world::OccupancyGrid g = world::build_occupancy_map(scans, o);
  // Bounds: the walls' cells plus the margin, on the 5 cm lattice.
  EXPECT_NEAR(g.origin().x(), -2.55, 1e-9);
  EXPECT_NEAR(g.max_corner().x(), 2.55, 1e-9);
  EXPECT_EQ(g.width(), 102);
  for (double y : {-1.5, 0.0, 1.2}) {
    EXPECT_TRUE(g.is_occupied({h, y})) << y;
    EXPECT_TRUE(g.is_occupied({-h, y})) << y;
    EXPECT_TRUE(g.is_occupied({y, h})) << y;
  }
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(-1.8, 0.3)})
    EXPECT_TRUE(g.is_free(p)) << p.transpose();
  EXPECT_EQ(g.value_at({2.3, 0.0}), world::OccupancyGrid::kUnknown);  // behind the wall
  // 4 walls of about 81 cells.
  EXPECT_NEAR(static_cast<double>(g.count(world::OccupancyGrid::kOccupied)), 4 * 81, 12);
}

// A beam with no return clears as far as the sensor reaches and marks nothing.
TEST(BuildOccupancyMap, NoReturnClearsToTheSensorRange) {
  world::PosedScan one;
  one.scan.range_max = 3.0;
  one.scan.ranges = {3.0f};  // no return, straight along +x from (0.025, 0.025)
  one.robot_pose = world::Pose2(0.025, 0.025, 0.0);
  world::MappingOptions o;
  o.margin = 0.0;
  const world::OccupancyGrid g = world::build_occupancy_map({one}, o);
  EXPECT_EQ(g.width(), 61);  // x from 0 to 3.05
  EXPECT_EQ(g.height(), 1);
  EXPECT_EQ(g.count(world::OccupancyGrid::kOccupied), 0u);
  EXPECT_EQ(g.count(world::OccupancyGrid::kFree), 61u);
}

TEST(BuildOccupancyMap, RejectsNoScansAndBadOptions) {
  EXPECT_THROW(world::build_occupancy_map({}), std::invalid_argument);
  world::PosedScan one;
  one.scan.range_max = 5.0;
  one.scan.ranges = {1.0f};
  world::MappingOptions o;
  o.resolution = 0.0;
  EXPECT_THROW(world::build_occupancy_map({one}, o), std::invalid_argument);
}

}  // namespace
