#include "sim/coverage_route.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/path_planner.h"

namespace {

// A free 10 x 6 m grid (0.05 m cells) at the origin, with optional occupied boxes.
world::OccupancyGrid open_floor(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& boxes = {}) {
  world::OccupancyGrid g(200, 120, 0.05, {0.0, 0.0});
  for (int r = 0; r < g.height(); ++r)
    for (int c = 0; c < g.width(); ++c)
      for (const auto& [lo, hi] : boxes) {
        const Eigen::Vector2d p = g.cell_center(c, r);
        if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())
          g.set(c, r, world::OccupancyGrid::kOccupied);
      }
  return g;
}

cameras::FloorRegion rectangle(double x0, double y0, double x1, double y1) {
  cameras::FloorRegion r;
  r.outer.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  return r;
}

bool inside(const Eigen::Vector2d& p, double x0, double y0, double x1, double y1, double tolerance) {
  return p.x() >= x0 - tolerance && p.x() <= x1 + tolerance && p.y() >= y0 - tolerance && p.y() <= y1 + tolerance;
}

// A 6 x 2 m view at (1..7, 1..3); margin 0.3 leaves 1.3..6.7 x 1.3..2.7,
// whose cell centres span 1.325..6.675 x 1.325..2.675.
TEST(CoverageZigzag, RectangleTwoPerpendicularPasses) {
  const auto map = open_floor();
  const world::DistanceField field(map, 1.0);
  const auto route = sim::coverage_zigzag(rectangle(1, 1, 7, 3), map, field);
  EXPECT_NEAR(std::abs(route.principal_direction.x()), 1.0, 1e-9);
  int along = 0, across = 0;
  for (const auto& line : route.lines) {
    const Eigen::Vector2d d = line.end - line.start;
    if (line.pass == 0) {
      ++along;
      EXPECT_NEAR(d.y(), 0.0, 1e-9);
      EXPECT_NEAR(std::abs(d.x()), 5.39, 0.02);
    } else {
      ++across;
      EXPECT_EQ(line.pass, 1);
      EXPECT_NEAR(d.x(), 0.0, 1e-9);
      EXPECT_NEAR(std::abs(d.y()), 1.39, 0.02);
    }
  }
  // Across 1.35 m: 1 + floor(1.35 / 0.4) = 4 lines; across 5.35 m: 1 + 13 = 14.
  EXPECT_EQ(along, 4);
  EXPECT_EQ(across, 14);
  for (const auto& p : route.waypoints) EXPECT_TRUE(inside(p, 1.3, 1.3, 6.7, 2.7, 0.05)) << p.transpose();
  // Neighbouring lines of a pass run opposite ways (boustrophedon), 0.4 apart.
  for (std::size_t i = 1; i < route.lines.size(); ++i) {
    const auto &a = route.lines[i - 1], &b = route.lines[i];
    if (a.pass != b.pass) continue;
    EXPECT_LT((a.end - a.start).dot(b.end - b.start), 0.0);
    EXPECT_NEAR((b.start - a.end).norm(), 0.4, 1e-9);
  }
  // Lines 4 x 5.4 + 14 x 1.4 = 41.2 m (each a quarter cell short: it ends at its
  // last sample inside), joins 3 x 0.4 + 13 x 0.4 + a short one between the passes.
  EXPECT_NEAR(route.sweep_length, 41.2, 0.3);
  EXPECT_NEAR(sim::polyline_length(route.waypoints), 41.2 + 6.4, 0.5);
}

TEST(CoverageZigzag, MorePassesOffsetByHalfTheSpacing) {
  const auto map = open_floor();
  const world::DistanceField field(map, 1.0);
  sim::CoverageParams params;
  params.passes = 3;
  const auto route = sim::coverage_zigzag(rectangle(1, 1, 7, 3), map, field, params);
  std::vector<double> pass0, pass2;
  for (const auto& line : route.lines) (line.pass == 0 ? pass0 : pass2).push_back(line.start.y());
  ASSERT_FALSE(pass2.empty());
  // Pass 0 at y 1.4, 1.8, 2.2, 2.6; pass 2 half a spacing further: 1.6, 2.0, 2.4 (2.8 is outside).
  for (const auto& line : route.lines)
    if (line.pass == 2) {
      const double k = (line.start.y() - 1.6) / 0.4;
      EXPECT_NEAR(k, std::round(k), 1e-9);
    }
  // min_sweep_length adds passes until the lines are long enough.
  params.passes = 1;
  params.min_sweep_length = 60.0;
  const auto longer = sim::coverage_zigzag(rectangle(1, 1, 7, 3), map, field, params);
  EXPECT_GE(longer.sweep_length, 60.0);
  EXPECT_GE(longer.lines.back().pass, 2);
}

TEST(CoverageZigzag, JoinsGoAroundObstaclesAndKeepClearance) {
  // A pillar in the middle of the view: lines stop short of it, joins go round it.
  const auto map = open_floor({{{3.9, 1.9}, {4.1, 2.1}}});
  const world::DistanceField field(map, 1.0);
  const auto route = sim::coverage_zigzag(rectangle(1, 1, 7, 3), map, field);
  ASSERT_GE(route.lines.size(), 4u);
  EXPECT_GT(route.waypoints.size(), 2 * route.lines.size()) << "expected some planned joins";
  for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i)
    EXPECT_TRUE(sim::segment_clear(map, field, route.waypoints[i], route.waypoints[i + 1], 0.35)) << i;
}

TEST(CoverageZigzag, SweepsOnlyTheLargestPiece) {
  cameras::FloorRegion two = rectangle(1, 1, 7, 3);
  two.outer.push_back({{8, 4}, {9.5, 4}, {9.5, 5.5}, {8, 5.5}});
  const auto map = open_floor();
  const world::DistanceField field(map, 1.0);
  const auto route = sim::coverage_zigzag(two, map, field);
  ASSERT_FALSE(route.waypoints.empty());
  for (const auto& p : route.waypoints) EXPECT_TRUE(inside(p, 1.3, 1.3, 6.7, 2.7, 0.05)) << p.transpose();
  // Nothing passable in the view: no route.
  const auto covered = open_floor({{{0.5, 0.5}, {7.5, 3.5}}});
  const world::DistanceField covered_field(covered, 1.0);
  EXPECT_TRUE(sim::coverage_zigzag(rectangle(1, 1, 7, 3), covered, covered_field).lines.empty());
}

}  // namespace
