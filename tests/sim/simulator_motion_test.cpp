// The robot's motion in Box2D: driving, accelerating, walls, controllers, kidnaps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "matchers.h"
#include "sim/controllers.h"
#include "sim_test_util.h"

using sim_test::empty_room;
using sim_test::exact_config;
using sim_test::run;
using sim_test::scripted;
using testing_util::PoseNear;

TEST(SimulatorMotion, StraightAtHalfAMetrePerSecondForTwoSecondsMovesOneMetre) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 3.0);
  c.robots[0].controller = scripted({{2.0, 0.5, 0.5}});
  sim::Simulator s(c);
  run(s);
  EXPECT_THAT(s.true_pose(), PoseNear(world::Pose2(1.0, 0.0, 0.0), 1e-4));
  // Noise-free encoders agree, in the odometry frame that starts at the start pose.
  EXPECT_THAT(s.odometry_pose(), PoseNear(world::Pose2(1.0, 0.0, 0.0), 1e-4));
}

TEST(SimulatorMotion, AccelerationLimitRampsTheSpeed) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 2.0);
  c.robots[0].robot.max_wheel_acceleration = 0.5;
  c.robots[0].controller = scripted({{2.0, 0.5, 0.5}});
  sim::Simulator s(c);
  run(s);
  // 1 s ramp to 0.5 m/s (0.25 m), then 1 s at 0.5 m/s (0.5 m); half a step's error from the ramp.
  EXPECT_NEAR(s.true_pose().x, 0.75, 0.005);
}

TEST(SimulatorMotion, TurningOnTheSpotKeepsThePosition) {
  sim::SimulatorConfig c = exact_config(empty_room(), {1.0, 2.0, 0.0}, 2.0);
  // Wheels at -/+ 0.33 * pi / 4 m/s for 1 s: (0.33 pi / 2) / 0.33 = pi / 2 rad.
  const double v = 0.33 * M_PI / 4.0;
  c.robots[0].controller = scripted({{1.0, -v, v}});
  sim::Simulator s(c);
  run(s);
  EXPECT_THAT(s.true_pose(), PoseNear(world::Pose2(1.0, 2.0, M_PI / 2), 1e-4));
}

TEST(SimulatorMotion, RobotCannotDriveThroughAWall) {
  world::WorldGeometry w = empty_room();
  w.walls.push_back({{2.0, -3.0}, {2.0, 3.0}});  // face at x = 1.95
  sim::SimulatorConfig c = exact_config(w, {0.0, 0.0, 0.0}, 10.0);
  c.robots[0].controller = scripted({{10.0, 0.5, 0.5}});
  sim::Simulator s(c);
  run(s);
  // Stopped at the wall: face 1.95 less the 0.25 m radius (Box2D keeps a skin of about 1 cm).
  EXPECT_LT(s.true_pose().x, 1.70 + 1e-3);
  EXPECT_GT(s.true_pose().x, 1.65);
  EXPECT_NEAR(s.true_pose().y, 0.0, 1e-3);
  // The wheels kept turning: the encoders report the full 5 m.
  EXPECT_NEAR(s.odometry_pose().x, 5.0, 0.01);
}

TEST(SimulatorMotion, KidnapMovesTheTruePoseAndNotTheOdometry) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 2.0);
  c.events.push_back({1.0, sim::EventConfig::Kind::kKidnap, {5.0, 5.0, 1.0}, ""});
  sim::Simulator s(c);
  std::vector<world::Event> events;
  run(s, [&](const world::Measurement& m) {
    if (auto e = std::get_if<world::Event>(&m)) events.push_back(*e);
  });
  EXPECT_THAT(s.true_pose(), PoseNear(world::Pose2(5.0, 5.0, 1.0), 1e-5));
  EXPECT_THAT(s.odometry_pose(), PoseNear(world::Pose2(0.0, 0.0, 0.0), 1e-9));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "kidnap");
  EXPECT_EQ(events[0].source, "robot");
  EXPECT_DOUBLE_EQ(events[0].stamp, 1.0);
  EXPECT_DOUBLE_EQ(events[0].x, 5.0);
}

TEST(SimulatorMotion, WaypointControllerVisitsEveryWaypoint) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 40.0);
  c.robots[0].robot.max_wheel_acceleration = 1.0;
  c.robots[0].controller.type = sim::ControllerConfig::Type::kWaypoints;
  c.robots[0].controller.speed = 0.4;
  c.robots[0].controller.waypoints = {{2.0, 0.0}, {2.0, 2.0}, {-1.0, 2.0}};
  sim::Simulator s(c);
  std::vector<double> closest(3, 1e9);
  run(s, [&](const world::Measurement& m) {
    if (auto g = std::get_if<world::GroundTruth>(&m))
      for (std::size_t i = 0; i < 3; ++i) closest[i] = std::min(closest[i], (g->pose.translation() - c.robots[0].controller.waypoints[i]).norm());
  });
  EXPECT_TRUE(s.controller().done());
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(closest[i], 0.1) << "waypoint " << i;
  // Braked to a stop within the tolerance of the last one.
  EXPECT_LT((s.true_pose().translation() - Eigen::Vector2d(-1.0, 2.0)).norm(), 0.12);
}

TEST(SimulatorMotion, ZigzagCoversItsPolygon) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 120.0);
  c.robots[0].robot.max_wheel_acceleration = 1.0;
  c.robots[0].controller.type = sim::ControllerConfig::Type::kZigzag;
  c.robots[0].controller.speed = 0.4;
  c.robots[0].controller.polygon = {{1.0, 1.0}, {4.0, 1.0}, {4.0, 3.0}, {1.0, 3.0}};
  c.robots[0].controller.zigzag_spacing = 0.4;
  c.robots[0].controller.zigzag_margin = 0.3;
  sim::Simulator s(c);
  std::vector<Eigen::Vector2d> path;
  run(s, [&](const world::Measurement& m) {
    if (auto g = std::get_if<world::GroundTruth>(&m)) path.push_back(g->pose.translation());
  });
  EXPECT_TRUE(s.controller().done());
  // Every point of the polygon is near the path: lines 0.35 m apart, 0.3 m margins,
  // so the farthest are the corners, 0.3 sqrt(2) = 0.42 m from the turn points.
  double worst = 0.0;
  for (double x = 1.0; x <= 4.0 + 1e-9; x += 0.1)
    for (double y = 1.0; y <= 3.0 + 1e-9; y += 0.1) {
      double nearest = 1e9;
      for (const auto& p : path) nearest = std::min(nearest, (p - Eigen::Vector2d(x, y)).norm());
      worst = std::max(worst, nearest);
    }
  EXPECT_LT(worst, 0.3 * std::sqrt(2.0) + 0.08);
}

TEST(SimulatorMotion, LongSpinKeepsAnAccurateHeading) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 61.0);
  // -/+ 0.165 m/s on a 0.33 m wheel base: 1 rad/s for 60 s.
  c.robots[0].controller = scripted({{60.0, -0.165, 0.165}});
  sim::Simulator s(c);
  run(s);
  EXPECT_NEAR(world::angle_difference(s.true_pose().theta, 60.0), 0.0, 2e-3);
  EXPECT_NEAR(world::angle_difference(s.odometry_pose().theta, 60.0), 0.0, 1e-6);
}

TEST(SimulatorMotion, UnequalWheelScalesMakeOdometryCurveWhileTheRobotGoesStraight) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 3.0);
  c.robots[0].odometry.encoders.right_scale_error = 0.01;
  c.robots[0].controller = scripted({{2.0, 0.5, 0.5}});
  sim::Simulator s(c);
  run(s);
  EXPECT_NEAR(s.true_pose().theta, 0.0, 1e-6);
  EXPECT_NEAR(s.odometry_pose().theta, 0.01 * 1.0 / 0.33, 1e-6);  // 1 cm more on the right over 1 m
}

TEST(SimulatorMotion, PerfectOdometryModelsFollowTheBody) {
  for (auto model : {sim::OdometryNoiseConfig::Model::kNone, sim::OdometryNoiseConfig::Model::kThrun}) {
    sim::SimulatorConfig c = exact_config(empty_room(), {1.0, 1.0, 0.5}, 4.0);
    c.robots[0].odometry.model = model;
    c.robots[0].odometry.thrun = {0.0, 0.0, 0.0, 0.0};
    c.robots[0].controller = scripted({{3.0, 0.2, 0.4}});
    sim::Simulator s(c);
    run(s);
    // Odometry frame = the start pose: start * odometry is the true pose.
    EXPECT_THAT(c.robots[0].robot.start * s.odometry_pose(), PoseNear(s.true_pose(), 1e-4));
  }
}
