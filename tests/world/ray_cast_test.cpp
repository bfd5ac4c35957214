#include "world/ray_cast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "world/generators.h"

using world::OccupancyGrid;

TEST(RayCast, RobotFacingAWallFourMetresAwayReadsFour) {
  world::WorldGeometry w;
  w.boxes.push_back({{0.5, 0.0}, {1.0, 4.0}, 0.0, 2.0, {}});  // face at x = 0
  const OccupancyGrid g = world::rasterize(w, {0.05, 5.0, false});
  const auto r = world::cast_ray(g, {-4.0, 0.0}, 0.0, 8.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 4.0, 1e-6);
}

TEST(RayCast, FiveByFiveByHand) {
  OccupancyGrid g(5, 5, 1.0, {0, 0}, OccupancyGrid::kFree);
  for (int r = 0; r < 5; ++r) g.set(4, r, OccupancyGrid::kOccupied);  // east column
  EXPECT_NEAR(*world::cast_ray(g, {0.5, 0.5}, 0.0, 10.0), 3.5, 1e-12);
  // 45 degrees from (0.5, 0.5): enters column 4 at x = 4, travelled 3.5 * sqrt(2).
  EXPECT_NEAR(*world::cast_ray(g, {0.5, 0.5}, M_PI / 4, 10.0), 3.5 * std::sqrt(2.0), 1e-9);
  EXPECT_FALSE(world::cast_ray(g, {0.5, 0.5}, M_PI, 10.0).has_value());  // leaves the grid
  EXPECT_FALSE(world::cast_ray(g, {0.5, 0.5}, 0.0, 3.0).has_value());    // beyond max range
  EXPECT_DOUBLE_EQ(*world::cast_ray(g, {4.5, 2.5}, 0.0, 10.0), 0.0);     // starts inside
  EXPECT_NEAR(*world::cast_ray(g, {2.5, 4.5}, -M_PI / 2 + M_PI / 2, 10.0), 1.5, 1e-12);
}

TEST(RayCast, AxisAlignedRaysDoNotDivideByZero) {
  OccupancyGrid g(5, 5, 1.0, {0, 0}, OccupancyGrid::kFree);
  g.set(2, 4, OccupancyGrid::kOccupied);
  EXPECT_NEAR(*world::cast_ray(g, {2.5, 0.5}, M_PI / 2, 10.0), 3.5, 1e-12);
}

TEST(RayCast, InsideTheCorridorBothWaysAgree) {
  world::CorridorParams p;
  p.length = 10.0;
  p.width = 2.0;
  const OccupancyGrid g = world::rasterize(world::make_corridor(p));
  // Walls 0.1 thick centred on y = +-1: inner faces at +-0.95.
  EXPECT_NEAR(*world::cast_ray(g, {0.0, 0.0}, M_PI / 2, 8.0), 0.95, 0.05 + 1e-9);
  EXPECT_NEAR(*world::cast_ray(g, {0.0, 0.0}, -M_PI / 2, 8.0), 0.95, 0.05 + 1e-9);
  EXPECT_NEAR(*world::cast_ray(g, {0.0, 0.0}, 0.0, 8.0), 4.95, 0.05 + 1e-9);
}

TEST(RayCast, AClearanceFieldOfAnotherGridIsRefused) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const OccupancyGrid other(10, 10, 0.05, {0.0, 0.0});
  const world::DistanceField wrong(other, 8.0);
  EXPECT_THROW(world::cast_ray(g, {1.0, 5.0}, 0.0, 8.0, &wrong), std::invalid_argument);
}

TEST(RayCast, ClearanceJumpsGiveTheSameAnswerOnTheOffice) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const world::DistanceField clearance(g, 8.0);
  int compared = 0, jumped_far = 0;
  for (int row = 2; row < g.height(); row += 7)
    for (int col = 3; col < g.width(); col += 11) {
      if (!g.is_free(g.cell_center(col, row))) continue;
      for (int a = 0; a < 72; ++a) {
        const double angle = a * M_PI / 36.0 + 0.013;
        const auto plain = world::cast_ray(g, g.cell_center(col, row), angle, 8.0);
        const auto fast = world::cast_ray(g, g.cell_center(col, row), angle, 8.0, &clearance);
        ASSERT_EQ(plain.has_value(), fast.has_value()) << col << "," << row << " angle " << angle;
        if (plain) {
          ASSERT_NEAR(*plain, *fast, 1e-9) << col << "," << row << " angle " << angle;  // rounding of the jump only
          jumped_far += *plain > 3.0;
        }
        ++compared;
      }
    }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(jumped_far, 500);  // many rays cross open space longer than 3 m
}
