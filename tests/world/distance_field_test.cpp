#include "world/distance_field.h"

#include <gtest/gtest.h>

#include <cmath>

using world::DistanceField;
using world::OccupancyGrid;

TEST(DistanceField, FiveByFiveByHand) {
  // One occupied cell in the middle of a 5x5 grid at 1 m.
  OccupancyGrid g(5, 5, 1.0, {0, 0}, OccupancyGrid::kFree);
  g.set(2, 2, OccupancyGrid::kOccupied);
  const DistanceField d(g, 10.0);
  EXPECT_FLOAT_EQ(d.at(2, 2), 0.0f);
  EXPECT_FLOAT_EQ(d.at(3, 2), 1.0f);
  EXPECT_FLOAT_EQ(d.at(0, 2), 2.0f);
  EXPECT_NEAR(d.at(0, 0), 2.0 * std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(d.distance({4.5, 3.5}), std::sqrt(5.0), 1e-3);
  EXPECT_FLOAT_EQ(d.distance({-1.0, 0.0}), 10.0f);  // outside the grid
}

TEST(DistanceField, CapsAtMaxDistanceAndHandlesEmptyGrid) {
  OccupancyGrid g(50, 1, 0.1, {0, 0}, OccupancyGrid::kFree);
  g.set(0, 0, OccupancyGrid::kOccupied);
  const DistanceField d(g, 2.0);
  EXPECT_NEAR(d.at(10, 0), 1.0, 1e-5);
  EXPECT_FLOAT_EQ(d.at(49, 0), 2.0f);
  const DistanceField empty(OccupancyGrid(3, 3, 1.0, {0, 0}), 4.0);
  EXPECT_FLOAT_EQ(empty.at(1, 1), 4.0f);
}
