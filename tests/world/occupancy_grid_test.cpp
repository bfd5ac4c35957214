#include "world/occupancy_grid.h"

#include <gtest/gtest.h>

#include "world/generators.h"
#include "world/yaml_reader.h"

using world::OccupancyGrid;

TEST(OccupancyGrid, CellIndexingByHand) {
  OccupancyGrid g(4, 3, 0.5, {-1.0, 2.0});
  EXPECT_EQ(g.cell_of({-1.0, 2.0}).col, 0);
  EXPECT_EQ(g.cell_of({0.74, 2.6}).col, 3);
  EXPECT_EQ(g.cell_of({0.74, 2.6}).row, 1);
  EXPECT_EQ(g.cell_of({-1.01, 2.0}).col, -1);
  EXPECT_EQ(g.cell_center(0, 0), Eigen::Vector2d(-0.75, 2.25));
  EXPECT_EQ(g.max_corner(), Eigen::Vector2d(1.0, 3.5));
  g.set(3, 1, OccupancyGrid::kOccupied);
  EXPECT_TRUE(g.is_occupied({0.9, 2.9}));
  EXPECT_TRUE(g.is_free({0.0, 2.1}));
  EXPECT_EQ(g.value_at({5.0, 5.0}), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.count(OccupancyGrid::kOccupied), 1u);
}

TEST(Rasterize, BoxFillsExactlyItsCells) {
  world::WorldGeometry w;
  w.boxes.push_back({{0.5, 0.5}, {1.0, 1.0}, 0.0, 1.0, {}});
  const OccupancyGrid g = world::rasterize(w, {0.1, 0.5, false});
  EXPECT_EQ(g.count(OccupancyGrid::kOccupied), 100u);  // 1 m^2 at 10 cm
  EXPECT_TRUE(g.is_occupied({0.05, 0.05}));
  EXPECT_TRUE(g.is_occupied({0.95, 0.95}));
  EXPECT_FALSE(g.is_occupied({-0.05, 0.5}));
  EXPECT_FALSE(g.is_occupied({1.05, 0.5}));
}

TEST(Rasterize, WallThinnerThanACellSurvives) {
  world::WorldGeometry w;
  w.walls.push_back({{0.0, 0.0}, {2.0, 0.0}, 0.01, 2.0, {}});
  const OccupancyGrid g = world::rasterize(w, {0.05, 0.2, false});
  EXPECT_TRUE(g.is_occupied({1.0, 0.002}));
  EXPECT_GE(g.count(OccupancyGrid::kOccupied), 40u);
}

TEST(Rasterize, OutsideOfAnEnclosedWorldIsUnknown) {
  world::CorridorParams p;
  p.length = 4.0;
  p.width = 2.0;
  const OccupancyGrid g = world::rasterize(world::make_corridor(p), {0.05, 0.5, true});
  EXPECT_TRUE(g.is_free({0.0, 0.0}));
  EXPECT_EQ(g.value_at({0.0, 1.4}), OccupancyGrid::kUnknown);
  EXPECT_EQ(g.value_at({-2.3, 0.0}), OccupancyGrid::kUnknown);
  EXPECT_TRUE(g.is_occupied({2.0, 0.0}));
}

TEST(Rasterize, OpenWorldStaysFree) {
  world::WorldGeometry w;
  w.boxes.push_back({{0.0, 0.0}, {1.0, 1.0}, 0.0, 1.0, {}});
  const OccupancyGrid g = world::rasterize(w, {0.05, 0.5, true});
  EXPECT_TRUE(g.is_free({0.8, 0.8}));
  EXPECT_EQ(g.count(OccupancyGrid::kUnknown), 0u);
}

TEST(GeometryFromGrid, RoundTripsThroughRasterize) {
  OccupancyGrid g(6, 4, 0.5, {1.0, -1.0}, OccupancyGrid::kFree);
  for (int r = 0; r < 4; ++r) g.set(0, r, OccupancyGrid::kOccupied);  // a wall: one box
  g.set(3, 1, OccupancyGrid::kOccupied), g.set(4, 1, OccupancyGrid::kOccupied);
  g.set(3, 2, OccupancyGrid::kOccupied);
  const world::WorldGeometry w = world::geometry_from_grid(g);
  EXPECT_EQ(w.boxes.size(), 3u);
  const OccupancyGrid back = world::rasterize(w, {0.5, 0.0, false});
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 6; ++c) {
      const Eigen::Vector2d p = g.cell_center(c, r);
      EXPECT_EQ(back.is_occupied(p), g.at(c, r) == OccupancyGrid::kOccupied) << c << "," << r;
    }
}
