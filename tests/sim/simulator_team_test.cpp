// A team in the simulator: `robots:` parsed strictly, each robot a body
// the others' lasers see and bump into, its readings tagged with its index,
// and a team of one the same stream as a lone `robot:`.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/simulator.h"
#include "sim/stream_loop.h"
#include "physics.h"
#include "sim_test_util.h"
#include "world/generators.h"
#include "world/input_error.h"

namespace {

const world::WorldGeometry& office() {
  static const world::WorldGeometry w = world::make_office();
  return w;
}

sim::SimulatorConfig parse(const std::string& yaml) {
  return sim::parse_simulator_config(world::YamlNode::load_string(yaml, "team.yaml"), office());
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const world::InputError& e) {
    return e.key() + ": " + e.what();
  }
  return "(no error)";
}

std::vector<world::Measurement> stream_of(sim::SimulatorConfig c) {
  sim::Simulator s(std::move(c));
  std::vector<world::Measurement> out;
  sim::for_each_measurement(s, [&](const world::Measurement& m) { out.push_back(m); });
  return out;
}

// Two exact robots in the empty room, `gap` metres apart centre to centre on
// the x axis, facing each other.
sim::SimulatorConfig facing_pair(double gap, double duration_s) {
  sim::SimulatorConfig c = sim_test::exact_config(sim_test::empty_room(), {-0.5 * gap, 0.0, 0.0}, duration_s);
  sim::RobotSetup b = c.robots[0];
  b.id = "b";
  b.robot.start = {0.5 * gap, 0.0, M_PI};
  c.robots[0].id = "a";
  c.robots.push_back(b);
  return c;
}

}  // namespace

TEST(SimulatorTeam, RobotsListParsesWithDefaultsAndOwnSections) {
  const sim::SimulatorConfig c = parse(R"(
laser: {beam_count: 91}
odometry: {model: none}
robots:
  - {id: lead, start: [1.0, 5.2, 0.0], controller: {type: waypoints, waypoints: [[4, 5.2]]}}
  - id: follower
    start: [2.0, 5.2, 0.0]
    laser: {beam_count: 45}
    marker: {front_color: [250, 250, 0]}
events:
  - {time: 3, kind: kidnap, robot: follower, pose: [6, 5.2, 0]}
)");
  ASSERT_EQ(c.robots.size(), 2u);
  EXPECT_EQ(c.robots[0].id, "lead");
  EXPECT_EQ(c.robots[0].laser.beam_count, 91);  // the top-level section as the default
  EXPECT_EQ(c.robots[1].laser.beam_count, 45);  // its own
  EXPECT_EQ(c.robots[1].odometry.model, sim::OdometryNoiseConfig::Model::kNone);
  EXPECT_EQ(c.robots[0].controller.type, sim::ControllerConfig::Type::kWaypoints);
  EXPECT_EQ(c.robots[1].controller.type, sim::ControllerConfig::Type::kNone);
  // The first wears the default marker, the second the palette's next pair with its own front colour.
  EXPECT_EQ(c.robots[0].robot.description.marker.front_color.g, world::MarkerStyle{}.front_color.g);
  EXPECT_EQ(c.robots[1].robot.description.marker.front_color.r, 250);
  EXPECT_EQ(c.robots[1].robot.description.marker.back_color.b, sim::team_marker(1).back_color.b);
  ASSERT_EQ(c.events.size(), 1u);
  EXPECT_EQ(c.events[0].robot, 1u);
}

TEST(SimulatorTeam, BadTeamsAreRefusedNamingTheKey) {
  EXPECT_NE(error_of("robots: [{id: a, start: [1, 5.2, 0]}, {id: a, start: [3, 5.2, 0]}]").find("robots[1].id"),
            std::string::npos);
  EXPECT_NE(error_of("robots: [{id: a, start: [1, 5.2, 0]}, {id: b, start: [1.3, 5.2, 0]}]").find("overlap"),
            std::string::npos);
  EXPECT_NE(error_of("robot: {start: [1, 5.2, 0]}\nrobots: [{id: a, start: [3, 5.2, 0]}]").find("not both"),
            std::string::npos);
  EXPECT_NE(error_of("robots: [{id: a, start: [1, 5.2, 0]}]\ncontroller: {type: waypoints, waypoints: [[2, 5]]}")
                .find("each entry"),
            std::string::npos);
  EXPECT_NE(error_of("robots: [{id: a, start: [1, 5.2, 0], wings: 2}]").find("robots[0].wings"), std::string::npos);
  EXPECT_NE(error_of("robots: []").find("at least one"), std::string::npos);
  EXPECT_NE(error_of("robots: [{id: 'a b', start: [1, 5.2, 0]}]").find("letters, digits"), std::string::npos);
  EXPECT_NE(error_of("robots: [{id: a, start: [1, 5.2, 0]}]\nevents: [{time: 1, kind: kidnap, robot: z, "
                     "pose: [3, 5.2, 0]}]")
                .find("events[0].robot"),
            std::string::npos);
  EXPECT_NE(error_of("robot: {start: [1, 5.2, 0]}\nevents: [{time: 1, kind: camera_off, camera: c, robot: robot}]")
                .find("goes with kind: kidnap"),
            std::string::npos);
}

// A team of one is a lone robot: the same stream, bit for bit.
TEST(SimulatorTeam, TeamOfOneIsTheLoneRobotsStream) {
  const std::string body = "start: [1.0, 5.2, 0.0], controller: {type: waypoints, waypoints: [[6, 5.2]]}";
  const std::string rest = "\nduration: 4\nseed: 3\nlaser: {noise: {hit_sigma: 0.03}}\n";
  sim::SimulatorConfig lone = parse("robot: {start: [1.0, 5.2, 0.0]}\ncontroller: {type: waypoints, waypoints: [[6, 5.2]]}" + rest);
  sim::SimulatorConfig team = parse("robots: [{id: solo, " + body + "}]" + rest);
  const auto a = stream_of(lone), b = stream_of(team);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 100u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].index(), b[i].index()) << i;
    if (const auto* s = std::get_if<world::LaserScan>(&a[i])) {
      EXPECT_EQ(s->ranges, std::get<world::LaserScan>(b[i]).ranges);
    }
    if (const auto* o = std::get_if<world::OdometryReading>(&a[i])) {
      EXPECT_EQ(o->pose.x, std::get<world::OdometryReading>(b[i]).pose.x);
      EXPECT_EQ(o->pose.theta, std::get<world::OdometryReading>(b[i]).pose.theta);
    }
  }
}

// Each robot's readings carry its index; per stamp the first robot's come first.
TEST(SimulatorTeam, ReadingsAreTaggedAndOrderedByRobot) {
  const auto stream = stream_of(facing_pair(4.0, 1.0));
  std::vector<std::size_t> scans_by_robot(2, 0), odometry_by_robot(2, 0);
  double last_stamp = -1.0;
  std::size_t last_robot = 0;
  for (const auto& m : stream) {
    std::size_t robot = 0;
    if (const auto* s = std::get_if<world::LaserScan>(&m)) robot = s->robot, ++scans_by_robot.at(robot);
    else if (const auto* o = std::get_if<world::OdometryReading>(&m)) robot = o->robot, ++odometry_by_robot.at(robot);
    else if (const auto* g = std::get_if<world::GroundTruth>(&m)) robot = g->robot;
    else continue;
    const double t = world::stamp_of(m);
    if (t == last_stamp) {
      EXPECT_GE(robot, last_robot) << "at " << t;
    }
    last_stamp = t, last_robot = robot;
  }
  EXPECT_EQ(scans_by_robot[0], scans_by_robot[1]);
  EXPECT_EQ(scans_by_robot[0], 11u);  // 10 Hz over [0, 1] s
  EXPECT_EQ(odometry_by_robot[0], odometry_by_robot[1]);
}

// The other robot is a surface for the laser: a's forward beam ends on b's
// disc, gap - radius from a's centre (the laser sits 0.1 m ahead of it).
TEST(SimulatorTeam, EachLaserSeesTheOtherRobot) {
  const double gap = 3.0, radius = world::RobotDescription{}.footprint_radius;
  const auto stream = stream_of(facing_pair(gap, 0.0));
  int seen = 0;
  for (const auto& m : stream)
    if (const auto* s = std::get_if<world::LaserScan>(&m)) {
      const float ahead = s->ranges[s->ranges.size() / 2];
      EXPECT_NEAR(ahead, gap - radius - 0.1, 1e-4) << "robot " << s->robot;
      ++seen;
    }
  EXPECT_EQ(seen, 2);
  // Alone in the room, the same beam reads the wall 10 m away.
  sim::SimulatorConfig lone = facing_pair(gap, 0.0);
  lone.robots.pop_back();
  for (const auto& m : stream_of(lone))
    if (const auto* s = std::get_if<world::LaserScan>(&m)) {
      EXPECT_GT(s->ranges[s->ranges.size() / 2], 8.0 - 1e-3);
    }
}

// Two robots driving at each other collide and stop short of passing through.
TEST(SimulatorTeam, RobotsCollide) {
  sim::SimulatorConfig c = facing_pair(3.0, 8.0);
  for (auto& r : c.robots) r.controller = sim_test::scripted({{8.0, 0.4, 0.4}});
  sim::Simulator s(c);
  double closest = 1e9;
  sim::for_each_measurement(s, [&](const world::Measurement&) {
    closest = std::min(closest, (s.true_pose(0).translation() - s.true_pose(1).translation()).norm());
  });
  const double radius = world::RobotDescription{}.footprint_radius;
  EXPECT_GT(closest, 2.0 * radius - 0.02);
  EXPECT_LT(closest, 2.0 * radius + 0.05);  // they did meet
  EXPECT_LT(s.true_pose(0).x, 0.0);         // and neither passed the other
  EXPECT_GT(s.true_pose(1).x, 0.0);
}

// The laser's ray casts with teammates against Box2D's own tree query: the
// other robots' discs are hit, the caster's own is not.
TEST(SimulatorTeam, RayCastsThroughTeammatesMatchBox2dsTree) {
  std::vector<sim::RobotConfig> team(3);
  team[0].start = {0.0, 0.0, 0.0};
  team[1].start = {2.0, 0.3, 0.0};
  team[2].start = {-1.5, -2.0, 1.0};
  const sim::Physics physics(sim_test::empty_room(), team, {}, 0.01);
  int hits_on_teammates = 0;
  for (std::size_t from = 0; from < team.size(); ++from) {
    const Eigen::Vector2d origin = (team[from].start * world::Pose2(0.1, 0.0, 0.0)).translation();
    for (int k = 0; k < 720; ++k) {
      const double a = k * M_PI / 360.0;
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      const auto fast = physics.cast_ray(origin, d, 8.0, from);
      const auto tree = physics.cast_ray_reference(origin, d, 8.0, from);
      ASSERT_EQ(fast.has_value(), tree.has_value()) << from << " " << k;
      if (fast) {
        EXPECT_NEAR(*fast, *tree, 1e-5) << from << " " << k;
      }
      if (fast && *fast < 5.0) ++hits_on_teammates;  // the room's walls are farther
    }
  }
  EXPECT_GT(hits_on_teammates, 50);
}
