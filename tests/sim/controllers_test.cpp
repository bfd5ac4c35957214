#include "sim/controllers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

MATCHER_P2(PointNear, x, y, "") {
  *result_listener << "Actual: (" << arg.x() << ", " << arg.y() << ")";
  return std::abs(arg.x() - x) < 1e-9 && std::abs(arg.y() - y) < 1e-9;
}

}  // namespace

TEST(Zigzag, RectangleGivesEvenlySpacedAlternatingLines) {
  const std::vector<Eigen::Vector2d> rect{{0, 0}, {3, 0}, {3, 2}, {0, 2}};
  // Across the lines 0.3 .. 1.7 (margin 0.3): 1.4 m in gaps <= 0.4 -> 4 gaps of 0.35, 5 lines.
  const auto w = sim::zigzag_waypoints(rect, 0.4, 0.3, 0.0);
  ASSERT_EQ(w.size(), 10u);
  EXPECT_THAT(w[0], PointNear(0.3, 0.3));
  EXPECT_THAT(w[1], PointNear(2.7, 0.3));
  EXPECT_THAT(w[2], PointNear(2.7, 0.65));
  EXPECT_THAT(w[3], PointNear(0.3, 0.65));
  EXPECT_THAT(w[9], PointNear(2.7, 1.7));
}

TEST(Zigzag, DirectionTurnsTheLines) {
  const std::vector<Eigen::Vector2d> rect{{0, 0}, {3, 0}, {3, 2}, {0, 2}};
  // Lines along +y: the sweep frame's v axis is -x, so lines go from x = 2.7 towards x = 0.3.
  const auto w = sim::zigzag_waypoints(rect, 0.6, 0.3, M_PI / 2);
  ASSERT_EQ(w.size(), 10u);  // across: 2.4 m in gaps <= 0.6 -> 5 lines 0.6 apart
  EXPECT_NEAR(w[0].x(), 2.7, 1e-9);
  EXPECT_NEAR(w[0].y(), 0.3, 1e-9);
  EXPECT_NEAR(w[1].y(), 1.7, 1e-9);
  EXPECT_NEAR(w[2].x(), 2.1, 1e-9);
}

TEST(Zigzag, TriangleLinesEndAtItsEdges) {
  const std::vector<Eigen::Vector2d> tri{{0, 0}, {4, 0}, {0, 4}};
  // Lines at y = 0.5, 1.5, 2.5, 3.5; each spans x in [0, 4 - y] less 0.5 at both ends.
  const auto w = sim::zigzag_waypoints(tri, 1.0, 0.5, 0.0);
  ASSERT_EQ(w.size(), 8u);
  EXPECT_THAT(w[1], PointNear(3.0, 0.5));
  EXPECT_THAT(w[2], PointNear(2.0, 1.5));  // second line runs back from the hypotenuse
  EXPECT_THAT(w[3], PointNear(0.5, 1.5));
  EXPECT_THAT(w[7], PointNear(0.25, 3.5));  // too short for the margins: its middle
}

TEST(ScriptedController, HoldsEachSegmentThenStops) {
  sim::ScriptedController c({{1.0, 0.2, 0.3}, {2.0, -0.1, 0.1}});
  EXPECT_DOUBLE_EQ(c.command(0.5, {}).right, 0.3);
  EXPECT_DOUBLE_EQ(c.command(2.5, {}).left, -0.1);
  EXPECT_FALSE(c.done());
  EXPECT_DOUBLE_EQ(c.command(3.0, {}).left, 0.0);
  EXPECT_TRUE(c.done());
}

TEST(WaypointController, StraightAheadDrivesBothWheelsEqually) {
  sim::ControllerConfig cfg;
  cfg.speed = 0.3;
  sim::WaypointController c({{10.0, 0.0}}, cfg, sim::RobotConfig{});
  const sim::WheelSpeeds w = c.command(0.0, {0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(w.left, 0.3);
  EXPECT_DOUBLE_EQ(w.right, 0.3);
}

TEST(WaypointController, TargetBehindTurnsOnTheSpot) {
  sim::ControllerConfig cfg;
  sim::WaypointController c({{-5.0, 0.1}}, cfg, sim::RobotConfig{});
  const sim::WheelSpeeds w = c.command(0.0, {0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(w.left, -w.right);
  EXPECT_GT(w.right, 0.0);  // counter-clockwise: the target is a little to the left of behind
  EXPECT_LE(w.right, 0.6);  // within the wheel speed limit
}

TEST(WaypointController, ReachedWaypointsAdvanceAndFinish) {
  sim::ControllerConfig cfg;
  cfg.waypoint_tolerance = 0.1;
  sim::WaypointController c({{1.0, 0.0}, {2.0, 0.0}}, cfg, sim::RobotConfig{});
  c.command(0.0, {0.95, 0.0, 0.0});
  EXPECT_EQ(c.current_waypoint(), 1u);
  const sim::WheelSpeeds w = c.command(0.0, {1.98, 0.0, 0.0});
  EXPECT_TRUE(c.done());
  EXPECT_EQ(w.left, 0.0);
}

TEST(WaypointController, LoopAroundTheRobotDoesNotHang) {
  sim::ControllerConfig cfg;
  cfg.loop = true;
  sim::WaypointController c({{0.0, 0.0}, {0.05, 0.0}}, cfg, sim::RobotConfig{});
  c.command(0.0, {0.0, 0.0, 0.0});  // returns: both waypoints are within the tolerance
  EXPECT_FALSE(c.done());
}

TEST(SequenceController, RunsStepsInTurnWithTheirOwnClocks) {
  sim::ControllerConfig first, second;
  first.type = second.type = sim::ControllerConfig::Type::kScripted;
  first.segments = {{1.0, 0.2, 0.2}};
  second.segments = {{1.0, -0.1, 0.1}};
  sim::SequenceController c({first, second}, sim::RobotConfig{});
  EXPECT_DOUBLE_EQ(c.command(0.5, {}).left, 0.2);
  EXPECT_DOUBLE_EQ(c.command(1.0, {}).left, -0.1);  // the first is over: the second starts now
  EXPECT_EQ(c.current_step(), 1u);
  EXPECT_DOUBLE_EQ(c.command(1.9, {}).right, 0.1);   // 0.9 s into the second
  EXPECT_DOUBLE_EQ(c.command(2.0, {}).right, 0.0);
  EXPECT_TRUE(c.done());
}
