// The laser by Box2D ray casts, moving obstacles, and noise-stream independence.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"

using sim_test::empty_room;
using sim_test::exact_config;
using sim_test::run;

namespace {

std::vector<world::LaserScan> scans_of(sim::Simulator& s) {
  std::vector<world::LaserScan> scans;
  run(s, [&](const world::Measurement& m) {
    if (auto l = std::get_if<world::LaserScan>(&m)) scans.push_back(*l);
  });
  return scans;
}

}  // namespace

TEST(SimulatorLaser, BeamTowardsAWallFourMetresAwayReadsFour) {
  world::WorldGeometry w;
  w.name = "one box";
  w.boxes.push_back({{0.5, 0.0}, {1.0, 4.0}, 0.0, 2.0, {}});  // face at x = 0
  // The laser sits 0.1 m ahead of the robot's centre: put it at (-4, 0).
  sim::SimulatorConfig c = exact_config(w, {-4.1, 0.0, 0.0}, 0.0);
  sim::Simulator s(c);
  const auto scans = scans_of(s);
  ASSERT_EQ(scans.size(), 1u);
  const world::LaserScan& scan = scans[0];
  ASSERT_EQ(scan.ranges.size(), 181u);
  EXPECT_NEAR(scan.beam_angle(90), 0.0, 1e-12);
  EXPECT_NEAR(scan.ranges[90], 4.0, 1e-5);
  // 45 degrees to the left the beam meets the face at y = 4 > 2: past the box, nothing within 8 m.
  EXPECT_FLOAT_EQ(scan.ranges[135], 8.0f);
  // 10 degrees up: 4 / cos(10 deg) = 4.0617.
  EXPECT_NEAR(scan.ranges[100], 4.0 / std::cos(10.0 * M_PI / 180.0), 1e-5);
  EXPECT_DOUBLE_EQ(scan.sensor_pose.x, 0.1);
  EXPECT_NEAR(scan.angle_min, -M_PI / 2, 1e-12);
}

TEST(SimulatorLaser, ConcavePolygonIsSplitAndSeenWhole) {
  world::WorldGeometry w;
  w.name = "L";
  // An L-shaped counter: the laser at the origin looks +x at its inner corner.
  w.polygons.push_back({{{2, -2}, {4, -2}, {4, 2}, {3, 2}, {3, -1}, {2, -1}}, 0.9, {}});
  sim::SimulatorConfig c = exact_config(w, {-0.1, 0.0, 0.0}, 0.0);
  sim::Simulator s(c);
  const auto scans = scans_of(s);
  EXPECT_NEAR(scans[0].ranges[90], 3.0, 1e-5);  // the upright part of the L at x = 3
  // Straight down (beam 0) misses it; towards (2, -2) hits the corner region at y = -1 first.
  const double angle_to_low_arm = std::atan2(-1.5, 2.5);
  const std::size_t beam = static_cast<std::size_t>(std::lround((angle_to_low_arm + M_PI / 2) / (M_PI / 180)));
  EXPECT_LT(scans[0].ranges[beam], 8.0f);
}

TEST(SimulatorObstacles, ObstacleWalksItsPathAndTheLaserSeesIt) {
  sim::SimulatorConfig c = exact_config(empty_room(), {-0.1, 0.0, 0.0}, 2.0);
  sim::ObstacleConfig person;
  person.name = "person";
  person.radius = 0.3;
  person.waypoints = {{3.0, -2.0}, {3.0, 2.0}};
  person.speed = 1.0;
  c.obstacles = {person};
  sim::Simulator s(c);
  const auto scans = scans_of(s);
  ASSERT_EQ(scans.size(), 21u);
  // At t = 0 the person is at (3, -2): the straight-ahead beam sees the wall at x = 9.95 > 8.
  EXPECT_FLOAT_EQ(scans.front().ranges[90], 8.0f);
  // At t = 2 s it has walked 2 m to (3, 0): the beam stops 0.3 m before its centre.
  EXPECT_NEAR(scans.back().ranges[90], 2.7, 1e-4);
  const sim::SceneState scene = s.scene();
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_NEAR(scene.obstacles[0].pose.x, 3.0, 1e-5);
  EXPECT_NEAR(scene.obstacles[0].pose.y, 0.0, 1e-5);
}

TEST(SimulatorObstacles, StopAndStartEventsPauseTheWalk) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 3.0);
  sim::ObstacleConfig person;
  person.name = "person";
  person.waypoints = {{3.0, -2.0}, {3.0, 2.0}};
  person.speed = 1.0;
  c.obstacles = {person};
  c.events.push_back({1.0, sim::EventConfig::Kind::kObstacleStop, {}, "person"});
  c.events.push_back({2.0, sim::EventConfig::Kind::kObstacleStart, {}, "person"});
  sim::Simulator s(c);
  std::vector<std::string> kinds;
  run(s, [&](const world::Measurement& m) {
    if (auto e = std::get_if<world::Event>(&m)) kinds.push_back(e->kind + ":" + e->source);
  });
  // Walked 1 s, paused 1 s, walked 1 s: 2 m from (3, -2).
  EXPECT_NEAR(s.scene().obstacles[0].pose.y, 0.0, 1e-5);
  EXPECT_EQ(kinds, (std::vector<std::string>{"obstacle_stop:person", "obstacle_start:person"}));
}

TEST(SimulatorNoise, EachComponentHasItsOwnStream) {
  sim::SimulatorConfig c = exact_config(empty_room(), {0.0, 0.0, 0.0}, 3.0);
  c.robots[0].laser.noise = sim::LaserNoiseConfig{};  // default noise on
  c.robots[0].controller = sim_test::scripted({{3.0, 0.3, 0.35}});
  sim::Simulator a(c);
  const auto scans_a = scans_of(a);
  // Another odometry model draws differently from its own engine: the laser must not notice.
  c.robots[0].odometry.model = sim::OdometryNoiseConfig::Model::kThrun;
  sim::Simulator b(c);
  const auto scans_b = scans_of(b);
  ASSERT_EQ(scans_a.size(), scans_b.size());
  for (std::size_t i = 0; i < scans_a.size(); ++i) ASSERT_EQ(scans_a[i].ranges, scans_b[i].ranges) << i;
  // Nor does a camera added to the run.
  int captures = 0;
  sim::Simulator e(c);
  e.add_frame_sensor(std::make_unique<sim_test::FakeCamera>("east", 0.1, &captures));
  const auto scans_e = scans_of(e);
  EXPECT_EQ(captures, 31);
  for (std::size_t i = 0; i < scans_a.size(); ++i) ASSERT_EQ(scans_a[i].ranges, scans_e[i].ranges) << i;
  // A different seed does change the laser noise.
  c.seed = 2;
  sim::Simulator d(c);
  EXPECT_NE(scans_of(d)[5].ranges, scans_a[5].ranges);
}
