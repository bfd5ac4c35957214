#include "sim/config.h"
#include "sim/stream_loop.h"
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "world/generators.h"
#include "world/input_error.h"

namespace {

const world::WorldGeometry& office() {
  static const world::WorldGeometry w = world::make_office();
  return w;
}

sim::SimulatorConfig parse(const std::string& yaml) {
  return sim::parse_simulator_config(world::YamlNode::load_string(yaml, "scenario.yaml"), office());
}

// The InputError's key for a scenario that must be refused.
std::string error_key(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const world::InputError& e) {
    return e.key();
  }
  return "(no error)";
}

}  // namespace

TEST(SimulatorConfig, FullScenarioParses) {
  const sim::SimulatorConfig c = parse(R"(
name: ignored by sim
localizers: [ignored]
seed: 18446744073709551
duration: 12.5
physics_hz: 200
robot: {start: [1.0, 5.2, 0.5], max_wheel_speed: 0.5}
laser: {beam_count: 361, field_of_view_deg: 270, rate: 5, mount: [0.2, 0, 0], noise: {hit_sigma: 0.03, short_probability: 0.2}}
odometry: {model: thrun, rate: 10, alpha1: 0.1, alpha4: 0.4}
controller: {type: zigzag, polygon: [[5, 4.5], [9, 4.5], [9, 6], [5, 6]], spacing: 0.5, direction_deg: 90}
obstacles:
  - {name: bob, shape: box, size: [0.6, 0.4], waypoints: [[5, 5], [9, 5]], mode: loop, moving_at_start: false}
events:
  - {time: 9, kind: camera_off, camera: east}
  - {time: 3, kind: kidnap, pose: [15, 5.0, 3.0]}
  - {time: 4, kind: obstacle_start, obstacle: bob}
)");
  EXPECT_EQ(c.seed, 18446744073709551ULL);
  EXPECT_DOUBLE_EQ(c.duration_s, 12.5);
  EXPECT_DOUBLE_EQ(c.physics_hz, 200.0);
  EXPECT_DOUBLE_EQ(c.robots[0].robot.start.theta, 0.5);
  EXPECT_DOUBLE_EQ(c.robots[0].robot.max_wheel_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.robots[0].robot.wheel_base, 0.33);  // default kept
  EXPECT_EQ(c.robots[0].laser.beam_count, 361);
  EXPECT_NEAR(c.robots[0].laser.field_of_view, 1.5 * M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(c.robots[0].laser.noise.short_probability, 0.2);
  EXPECT_DOUBLE_EQ(c.robots[0].laser.noise.max_probability, 0.005);
  EXPECT_EQ(c.robots[0].odometry.model, sim::OdometryNoiseConfig::Model::kThrun);
  EXPECT_DOUBLE_EQ(c.robots[0].odometry.thrun.translation_noise_from_rotation, 0.4);
  EXPECT_EQ(c.robots[0].controller.type, sim::ControllerConfig::Type::kZigzag);
  EXPECT_NEAR(c.robots[0].controller.zigzag_direction, M_PI / 2, 1e-12);
  ASSERT_EQ(c.obstacles.size(), 1u);
  EXPECT_EQ(c.obstacles[0].shape, sim::ObstacleConfig::Shape::kBox);
  EXPECT_FALSE(c.obstacles[0].moving_at_start);
  ASSERT_EQ(c.events.size(), 3u);  // sorted by time
  EXPECT_EQ(c.events[0].kind, sim::EventConfig::Kind::kKidnap);
  EXPECT_EQ(c.events[2].target, "east");
}

TEST(SimulatorConfig, DefaultsArePioneerAndPaperValues) {
  const sim::SimulatorConfig c = parse("robot: {start: [1.0, 5.2, 0.0]}");
  EXPECT_DOUBLE_EQ(c.robots[0].robot.wheel_radius, 0.0975);
  EXPECT_DOUBLE_EQ(c.robots[0].robot.description.footprint_radius, 0.25);
  EXPECT_DOUBLE_EQ(c.robots[0].robot.max_wheel_speed, 0.6);
  EXPECT_EQ(c.robots[0].laser.beam_count, 181);
  EXPECT_DOUBLE_EQ(c.robots[0].laser.range_max, 8.0);
  EXPECT_DOUBLE_EQ(c.robots[0].laser.rate, 10.0);
  EXPECT_DOUBLE_EQ(c.robots[0].odometry.rate, 20.0);
  EXPECT_DOUBLE_EQ(c.physics_hz, 100.0);
  EXPECT_EQ(c.robots[0].controller.type, sim::ControllerConfig::Type::kNone);
}

TEST(SimulatorConfig, StartInsideAWallIsRefusedNamingTheKey) {
  // The outer south wall is centred on y = 0.
  EXPECT_EQ(error_key("robot: {start: [5.0, 0.1, 0.0]}"), "robot.start");
  EXPECT_EQ(error_key("robot: {start: [-3.0, 5.0, 0.0]}"), "robot.start");  // outside the map
  EXPECT_EQ(error_key("robot: {start: [5.0, 5.2]}"), "robot.start");       // not a pose
}

TEST(SimulatorConfig, KidnapIntoAWallIsRefused) {
  EXPECT_EQ(error_key("robot: {start: [1, 5.2, 0]}\nevents: [{time: 1, kind: kidnap, pose: [5.0, 12.0, 0]}]"),
            "events[0].pose");
}

TEST(SimulatorConfig, SequenceOfControllers) {
  const sim::SimulatorConfig c = parse(R"(
robot: {start: [1, 5.2, 0]}
controller:
  type: sequence
  steps:
    - {type: zigzag, polygon: [[5, 4.5], [9, 4.5], [9, 6], [5, 6]], speed: 0.2}
    - {type: waypoints, waypoints: [[18, 5.2]]}
)");
  ASSERT_EQ(c.robots[0].controller.steps.size(), 2u);
  EXPECT_EQ(c.robots[0].controller.steps[0].type, sim::ControllerConfig::Type::kZigzag);
  EXPECT_DOUBLE_EQ(c.robots[0].controller.steps[0].speed, 0.2);
  // A bad waypoint inside a step is named by its full path.
  EXPECT_EQ(error_key("robot: {start: [1, 5.2, 0]}\ncontroller: {type: sequence, steps: [{type: none}, "
                      "{type: waypoints, waypoints: [[6, 0.0]]}]}"),
            "controller.steps[1].waypoints[0]");
  EXPECT_EQ(error_key("robot: {start: [1, 5.2, 0]}\ncontroller: {type: sequence, speed: 1, steps: [{type: none}]}"),
            "controller.speed");
}

TEST(SimulatorConfig, ReadmeExampleParses) {
  const std::string readme = DSMCL_SOURCE_DIR "/sim/README.md";
  std::ifstream in(readme);
  ASSERT_TRUE(in) << readme;
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  const std::size_t begin = all.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = all.find("```", begin + 8);
  const sim::SimulatorConfig c = parse(all.substr(begin + 8, end - begin - 8));
  EXPECT_EQ(c.robots[0].controller.steps.size(), 2u);
  EXPECT_EQ(c.events.size(), 3u);
  // And it runs: three events, the last stamp at the duration.
  sim::Simulator s(c);
  int events = 0;
  double last = 0.0;
  sim::for_each_measurement(s, [&](const world::Measurement& m) {
    events += std::holds_alternative<world::Event>(m) ? 1 : 0;
    last = world::stamp_of(m);
  });
  EXPECT_EQ(events, 3);
  EXPECT_DOUBLE_EQ(last, 120.0);
}

TEST(SimulatorConfig, ZigzagIntoFurnitureIsRefused) {
  // The corridor bench covers x 3.0..4.2, y 4.3..4.7.
  EXPECT_EQ(error_key("robot: {start: [1, 5.2, 0]}\ncontroller: {type: zigzag, polygon: [[2, 4.4], [6, 4.4], [6, 6], [2, 6]]}"),
            "controller.polygon");
}

TEST(SimulatorConfig, UnreachableWaypointIsRefused) {
  // y = 0 is the outer south wall (no doors): nobody stands there.
  EXPECT_EQ(error_key("robot: {start: [1, 5.2, 0]}\ncontroller: {type: waypoints, waypoints: [[3, 5.2], [6, 0.0]]}"),
            "controller.waypoints[1]");
}

TEST(SimulatorConfig, TyposAndBadValuesNameTheirKey) {
  const std::string start = "robot: {start: [1, 5.2, 0]}\n";
  EXPECT_EQ(error_key(start + "laser: {beams: 10}"), "laser.beams");
  EXPECT_EQ(error_key(start + "laser: {noise: {short_probability: 0.7, max_probability: 0.5}}"), "laser.noise");
  EXPECT_EQ(error_key(start + "odometry: {model: encoders, alpha1: 0.1}"), "odometry.alpha1");
  EXPECT_EQ(error_key(start + "odometry: {model: magic}"), "odometry.model");
  EXPECT_EQ(error_key(start + "odometry: {faults: {sign_flips: {count: 2, duration: [7, 1]}}}"),
            "odometry.faults.sign_flips.duration");
  EXPECT_EQ(error_key(start + "odometry: {faults: {slips: {count: 2}}}"), "odometry.faults.slips");
  EXPECT_EQ(error_key(start + "controller: {type: waypoints}"), "controller.waypoints");
  EXPECT_EQ(error_key(start + "controller: {type: zigzag, polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}"),
            "controller.polygon");
  EXPECT_EQ(error_key(start + "obstacles: [{name: a, waypoints: [[1, 1]]}]"), "obstacles[0].waypoints");
  EXPECT_EQ(error_key(start + "obstacles: [{name: a, shape: circle, size: [1, 1], waypoints: [[1, 1], [2, 2]]}]"),
            "obstacles[0].size");
  EXPECT_EQ(error_key(start + "events: [{time: 1, kind: obstacle_stop, obstacle: ghost}]"), "events[0].obstacle");
  EXPECT_EQ(error_key(start + "events: [{time: 1, kind: camera_off, pose: [1, 1, 0]}]"), "events[0].pose");
  EXPECT_EQ(error_key(start + "seed: -4"), "seed");
  EXPECT_EQ(error_key(start + "duration: 0"), "duration");
  EXPECT_EQ(error_key(start + "physics_hz: 15"), "physics_hz");  // below the 20 Hz odometry
  EXPECT_EQ(error_key("laser: {}"), "robot");
}
