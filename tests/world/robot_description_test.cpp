// The robot description: the one place the footprint and the marker's
// geometry and colour are written.

#include "world/robot_description.h"

#include <gtest/gtest.h>

namespace {

TEST(RobotDescription, DefaultsAreTheShippedRobot) {
  const world::RobotDescription robot;
  EXPECT_EQ(robot.footprint_radius, 0.25);
  EXPECT_EQ(robot.body_height, 0.4);
  EXPECT_TRUE(robot.body_color == (world::Color{128, 128, 128}));
  EXPECT_EQ(robot.marker.shape, world::MarkerStyle::Shape::disc);
  EXPECT_EQ(robot.marker.radius, 0.12);
  EXPECT_TRUE(robot.marker.front_color == (world::Color{235, 20, 235}));  // magenta ahead
  EXPECT_TRUE(robot.marker.back_color == (world::Color{20, 200, 40}));    // green behind
}

TEST(RobotDescription, MarkerLiesFiveMillimetresAboveTheBody) {
  world::RobotDescription robot;
  EXPECT_EQ(robot.marker_height(), 0.4 + 0.005);
  EXPECT_DOUBLE_EQ(robot.marker_height(), 0.405);
  robot.body_height = 1.0;
  EXPECT_DOUBLE_EQ(robot.marker_height(), 1.005);
}

TEST(RobotDescription, DefaultMarkerHeightIsTheDefaultRobots) {
  EXPECT_EQ(world::default_marker_height(), world::RobotDescription{}.marker_height());
  // Bit for bit the 0.405 the calibration defaults wrote out before.
  EXPECT_EQ(world::default_marker_height(), 0.405);
}

}  // namespace
