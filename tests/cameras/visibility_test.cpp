#include "cameras/visibility.h"

#include <gtest/gtest.h>

#include "cameras/camera_model.h"

namespace {

using cameras::CameraIntrinsics;
using cameras::CameraPose;
using cameras::FloorRegion;
using cameras::LineOfSight;
using cameras::PinholeCamera;

world::Box box(Eigen::Vector2d centre, Eigen::Vector2d size, double height) {
  world::Box b;
  b.center = centre;
  b.size = size;
  b.height = height;
  return b;
}

// A 10 m x 10 m room with walls 2.5 m high.
world::WorldGeometry room() {
  world::WorldGeometry w;
  const Eigen::Vector2d c[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int i = 0; i < 4; ++i) w.walls.push_back({c[i], c[(i + 1) % 4], 0.1, 2.5, {}});
  return w;
}

// 2 m above (5, 5) looking down, 90 degrees across 640 x 480: sees
// x in [3, 7] (2 tan 45 deg) and y in [3.5, 6.5] (2 * 240 / 320) on the floor.
PinholeCamera downward() {
  return PinholeCamera(CameraIntrinsics::from_hfov(640, 480, M_PI / 2.0), CameraPose::look_at({5, 5, 2}, {5, 5, 0}));
}

TEST(LineOfSight, IsBlockedByABoxUnlessAboveIt) {
  world::WorldGeometry w;
  w.boxes.push_back(box({1.5, 0.0}, {1.0, 1.0}, 1.0));  // x in [1, 2], 1 m high
  const LineOfSight sight(w);
  EXPECT_FALSE(sight.clear({0, 0, 0.5}, {3, 0, 0.5}));
  EXPECT_TRUE(sight.clear({0, 0, 2.0}, {3, 0, 2.0}));
  EXPECT_TRUE(sight.clear({0, 0, 0.5}, {0, 3, 0.5}));  // beside it
  // Over the near edge (z = 1.1 at x = 1) but into the far face (z = 0.7 at x = 2).
  EXPECT_FALSE(sight.clear({0, 0, 1.5}, {3, 0, 0.3}));
  // Ending inside the box below its top: hidden.
  EXPECT_FALSE(sight.clear({0, 0, 3.0}, {1.5, 0, 0.5}));
  // Starting inside (a camera mounted in it): that box is ignored.
  EXPECT_TRUE(sight.clear({1.5, 0, 0.5}, {3, 0, 0.5}));
}

TEST(VisibleFloor, IsTheImageFootprintOnOpenFloor) {
  const FloorRegion region = downward().visible_floor_polygon(room());
  ASSERT_EQ(region.outer.size(), 1u);
  EXPECT_TRUE(region.holes.empty());
  // 4 m x 3 m, traced through the centres of 5 cm cells (half a cell in).
  EXPECT_NEAR(region.area(), 12.0, 0.4);
  EXPECT_TRUE(region.contains({5.0, 5.0}));
  EXPECT_TRUE(region.contains({3.2, 5.0}));
  EXPECT_FALSE(region.contains({2.8, 5.0}));
  EXPECT_FALSE(region.contains({5.0, 6.7}));
}

TEST(VisibleFloor, ExcludesObstaclesAndTheirShadows) {
  world::WorldGeometry w = room();
  // 0.2 m wide, 0.3 m high, 0.8 m left of the camera: it hides its own
  // footprint and the floor out to x = 5 - 0.9 * 2 / 1.7 = 3.94 behind it.
  w.boxes.push_back(box({4.2, 5.0}, {0.2, 0.2}, 0.3));
  const FloorRegion region = downward().visible_floor_polygon(w);
  ASSERT_EQ(region.holes.size(), 1u);
  EXPECT_FALSE(region.contains({4.2, 5.0}));
  EXPECT_FALSE(region.contains({4.0, 5.0}));
  EXPECT_TRUE(region.contains({3.85, 5.0}));
  EXPECT_TRUE(region.contains({4.4, 5.0}));
  EXPECT_NEAR(region.area(), 12.0 - 0.36 * 0.2, 0.45);
}

TEST(VisibleFloor, StopsAtWalls) {
  world::WorldGeometry w = room();
  w.walls.push_back({{6.0, 0.0}, {6.0, 10.0}, 0.1, 2.5, {}});  // x in [5.95, 6.05]
  const FloorRegion region = downward().visible_floor_polygon(w);
  EXPECT_TRUE(region.contains({5.85, 5.0}));
  EXPECT_FALSE(region.contains({6.5, 5.0}));
  EXPECT_NEAR(region.area(), 2.95 * 3.0, 0.35);
}

TEST(VisibleFloor, HonoursMaxRange) {
  cameras::VisibleFloorParams params;
  params.max_range = 1.0;
  const FloorRegion region = downward().visible_floor_polygon(room(), params);
  EXPECT_NEAR(region.area(), M_PI, 0.3);  // a 1 m disc around the camera's foot
  EXPECT_FALSE(region.contains({6.2, 5.0}));
}

}  // namespace
