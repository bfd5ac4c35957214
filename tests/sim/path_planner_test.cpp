#include "sim/path_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

// Rows top first ('#' occupied, '?' unknown, '.' free), 0.1 m cells, origin (0, 0).
world::OccupancyGrid literal_grid(const std::vector<std::string>& rows) {
  world::OccupancyGrid g(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), 0.1, {0.0, 0.0});
  for (int r = 0; r < g.height(); ++r)
    for (int c = 0; c < g.width(); ++c) {
      const char ch = rows[g.height() - 1 - r][c];
      g.set(c, r,
            ch == '#'   ? world::OccupancyGrid::kOccupied
            : ch == '?' ? world::OccupancyGrid::kUnknown
                        : world::OccupancyGrid::kFree);
    }
  return g;
}

// Brute force, independent of the distance field: metres to the nearest occupied cell centre.
double distance_to_occupied(const world::OccupancyGrid& g, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (int r = 0; r < g.height(); ++r)
    for (int c = 0; c < g.width(); ++c)
      if (g.at(c, r) == world::OccupancyGrid::kOccupied) d = std::min(d, (g.cell_center(c, r) - p).norm());
  return d;
}

// A wall at x 0.7..0.8 with a three-cell door at y 0.3..0.6. With clearance
// 0.15 only the door's middle row (y 0.4..0.5) is passable: its centre is
// 0.2 from the wall cells above and below, the rows beside it 0.1.
const std::vector<std::string> kWallWithDoor = {
    ".......#........",  // row 8 (y 0.8..0.9)
    ".......#........", ".......#........",
    "................",  // row 5
    "................",  // row 4: the door's middle
    "................",  // row 3
    ".......#........", ".......#........",
    ".......#........",  // row 0
};
constexpr double kClearance = 0.15;

TEST(PlanPath, GoesThroughTheDoorKeepingClearance) {
  const auto grid = literal_grid(kWallWithDoor);
  const world::DistanceField field(grid, 1.0);
  const Eigen::Vector2d from(0.25, 0.15), to(1.35, 0.15);
  const auto path = sim::plan_path(grid, field, from, to, kClearance);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->front(), from);
  EXPECT_EQ(path->back(), to);
  EXPECT_LE(path->size(), 5u) << "line of sight should leave few waypoints";
  bool crossed_in_door = false;
  for (std::size_t i = 0; i + 1 < path->size(); ++i) {
    const Eigen::Vector2d a = (*path)[i], b = (*path)[i + 1];
    for (int k = 0; k <= 100; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (k / 100.0);
      EXPECT_GE(distance_to_occupied(grid, p), kClearance) << "at (" << p.x() << ", " << p.y() << ")";
      if (std::abs(p.x() - 0.75) < 0.01) crossed_in_door |= p.y() >= 0.4 && p.y() < 0.5;
    }
  }
  EXPECT_TRUE(crossed_in_door);
  // Straight 1.1 m; the detour up to the door and back: about 2 x sqrt(0.55^2 + 0.3^2) = 1.25 m.
  EXPECT_LT(sim::polyline_length(*path), 1.35);
}

TEST(PlanPath, NothingWhenTheDoorIsClosedOrTheGoalBlocked) {
  auto rows = kWallWithDoor;
  for (int r = 3; r <= 5; ++r) rows[r][7] = '#';
  const auto closed = literal_grid(rows);
  const world::DistanceField closed_field(closed, 1.0);
  EXPECT_FALSE(sim::plan_path(closed, closed_field, {0.25, 0.15}, {1.35, 0.15}, kClearance).has_value());

  const auto open = literal_grid(kWallWithDoor);
  const world::DistanceField field(open, 1.0);
  EXPECT_FALSE(sim::plan_path(open, field, {0.25, 0.15}, {0.75, 0.15}, kClearance).has_value());  // in the wall
  EXPECT_FALSE(sim::plan_path(open, field, {0.25, 0.15}, {0.65, 0.15}, kClearance).has_value());  // too close
  // Unknown counts as blocked: a door of unknown cells is closed.
  for (int r = 3; r <= 5; ++r) rows[r][7] = '?';
  const auto unknown = literal_grid(rows);
  const world::DistanceField unknown_field(unknown, 1.0);
  EXPECT_FALSE(sim::plan_path(unknown, unknown_field, {0.25, 0.15}, {1.35, 0.15}, kClearance).has_value());
}

TEST(PlanPath, LeavesAStartTooCloseToTheWall) {
  const auto grid = literal_grid(kWallWithDoor);
  const world::DistanceField field(grid, 1.0);
  const Eigen::Vector2d from(0.65, 0.15);  // 0.1 from the wall cell at (0.75, 0.15)
  ASSERT_FALSE(sim::passable(grid, field, from, kClearance));
  const auto path = sim::plan_path(grid, field, from, {0.25, 0.15}, kClearance);
  ASSERT_TRUE(path.has_value());
  ASSERT_GE(path->size(), 2u);
  EXPECT_TRUE(sim::passable(grid, field, (*path)[1], kClearance));
  EXPECT_LE(((*path)[1] - from).norm(), 0.5);
  // Without room to escape there is no path.
  EXPECT_FALSE(sim::plan_path(grid, field, from, {0.25, 0.15}, kClearance, 0.0).has_value());
}

TEST(PlanPath, SameInputsSamePath) {
  const auto grid = literal_grid(kWallWithDoor);
  const world::DistanceField field(grid, 1.0);
  const auto a = sim::plan_path(grid, field, {0.15, 0.85}, {1.45, 0.05}, kClearance);
  const auto b = sim::plan_path(grid, field, {0.15, 0.85}, {1.45, 0.05}, kClearance);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

}  // namespace
