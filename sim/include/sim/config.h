#pragma once
// Simulator configuration: one parameter struct per piece, each with its
// strict YAML loader next to it (unknown keys, wrong types and bad values
// throw world::InputError naming file, line and key). Every key, unit and
// default is listed in sim/README.md.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/odometry_faults.h"
#include "world/geometry.h"
#include "world/pose2.h"
#include "world/robot_description.h"
#include "world/yaml_reader.h"

namespace sim {

// A differential-drive robot; defaults are a Pioneer 3-DX.
struct RobotConfig {
  world::Pose2 start;                // world frame; YAML robot.start [x m, y m, theta rad], required
  double wheel_base = 0.33;          // metres between the two wheels' contact points
  double wheel_radius = 0.0975;      // metres
  world::RobotDescription description;  // footprint (YAML footprint_radius, the circle that collides) and marker
  double max_wheel_speed = 0.6;      // m/s, rim speed limit of each wheel
  double max_wheel_acceleration = 1.0;  // m/s^2, how fast a wheel's rim speed may change
  double mass = 9.0;                 // kg (what obstacles push against)
};
RobotConfig parse_robot_config(const world::YamlNode& node);

// The laser noise mixture of the paper's Fig. 1 (Probabilistic Robotics 6.3):
// with probability 1 - p_short - p_max - p_rand a Gaussian around the true
// range, else a short reading, a max-range reading or a uniform reading.
struct LaserNoiseConfig {
  double hit_sigma = 0.01;          // metres, standard deviation of the Gaussian part
  double short_probability = 0.01;  // p_short: unmodelled object in front
  double short_lambda = 0.5;        // 1/m, rate of the exponential for short readings
  double max_probability = 0.005;   // p_max: a reading of exactly range_max ("no return")
  double random_probability = 0.005;  // p_rand: uniform in [0, range_max)
};
LaserNoiseConfig parse_laser_noise_config(const world::YamlNode& node);

struct LaserConfig {
  bool enabled = true;
  int beam_count = 181;
  double field_of_view = M_PI;        // radians (YAML field_of_view_deg, degrees)
  double range_min = 0.02;            // metres
  double range_max = 8.0;             // metres; a beam with no hit reads range_max
  double rate = 10.0;                 // Hz (rounded to whole physics steps)
  world::Pose2 mount{0.1, 0.0, 0.0};  // laser in the robot frame
  LaserNoiseConfig noise;
};
LaserConfig parse_laser_config(const world::YamlNode& node);

// Wheel-encoder odometry: each wheel's travelled distance is scaled by
// (1 + scale_error), blurred by slip noise whose variance grows with the
// distance, counted in whole encoder ticks, then dead-reckoned with the
// nominal wheel base times (1 + wheel_base_error).
struct EncoderNoiseConfig {
  double left_scale_error = 0.0;    // fraction (0.01: the left wheel reads 1% long)
  double right_scale_error = 0.0;   // fraction
  double slip_sigma = 0.01;         // m / sqrt(m): std of a wheel's distance error after 1 m
  double wheel_base_error = 0.0;    // fraction of the wheel base odometry assumes wrong
  int ticks_per_revolution = 19150;  // 500-line encoder behind a 38.3:1 gearbox; 0: continuous
};

// Probabilistic Robotics 5.4, Table 5.6 (sample_motion_model_odometry),
// variances: rot1 noise var = alpha1 rot1^2 + alpha2 trans^2, etc.
struct ThrunOdometryNoiseConfig {
  double rotation_noise_from_rotation = 0.01;        // alpha1, rad^2/rad^2
  double rotation_noise_from_translation = 0.001;    // alpha2, rad^2/m^2
  double translation_noise_from_translation = 0.01;  // alpha3, m^2/m^2
  double translation_noise_from_rotation = 0.001;    // alpha4, m^2/rad^2
};

struct OdometryNoiseConfig {
  enum class Model { kEncoders, kThrun, kNone };
  Model model = Model::kEncoders;
  double rate = 20.0;  // Hz (rounded to whole physics steps)
  EncoderNoiseConfig encoders;
  ThrunOdometryNoiseConfig thrun;
  // Faults on top of either model (sim/odometry_faults.h), drawn from
  // derive_seed(seed, "odometry_faults") over [0, duration].
  OdometryFaultsConfig faults;
};
OdometryNoiseConfig parse_odometry_config(const world::YamlNode& node);

// One stretch of the scripted controller: wheel rim speeds held for a while.
struct WheelSpeedSegment {
  double duration = 0.0;     // seconds
  double left_speed = 0.0;   // m/s
  double right_speed = 0.0;  // m/s
};

struct ControllerConfig {
  enum class Type { kNone, kWaypoints, kZigzag, kScripted, kSequence };
  Type type = Type::kNone;
  double speed = 0.3;                       // m/s cruise speed (waypoints, zigzag)
  double waypoint_tolerance = 0.1;          // metres: a waypoint within this is reached
  double heading_gain = 2.0;                // 1/s: turn rate per radian of heading error
  std::vector<Eigen::Vector2d> waypoints;   // world frame (waypoints)
  bool loop = false;                        // waypoints: start again after the last
  std::vector<Eigen::Vector2d> polygon;     // zigzag: the area to sweep
  double zigzag_spacing = 0.4;              // metres between sweep lines
  double zigzag_margin = 0.3;               // metres kept from the polygon's edge
  double zigzag_direction = 0.0;            // radians: sweep lines run along this direction
  std::vector<WheelSpeedSegment> segments;  // scripted
  std::vector<ControllerConfig> steps;      // sequence: each runs until it is done, then the next
};
ControllerConfig parse_controller_config(const world::YamlNode& node);

// A moving obstacle (a person): walks along its waypoints at a speed.
struct ObstacleConfig {
  enum class Shape { kCircle, kBox };
  enum class Mode { kLoop, kPingPong };
  std::string name;
  Shape shape = Shape::kCircle;
  double radius = 0.25;                  // metres (circle)
  Eigen::Vector2d size{0.5, 0.3};        // metres (box), along its own x and y
  double yaw = 0.0;                      // radians (box), fixed while it walks
  double height = 1.7;                   // metres (for cameras)
  world::Color color{60, 90, 160};
  std::vector<Eigen::Vector2d> waypoints;  // world frame, >= 2
  double speed = 0.5;                    // m/s
  Mode mode = Mode::kPingPong;           // loop: back to the first; ping_pong: walk back
  bool moving_at_start = true;           // false: waits for an obstacle_start event
};
ObstacleConfig parse_obstacle_config(const world::YamlNode& node);

struct EventConfig {
  enum class Kind { kKidnap, kCameraOff, kCameraOn, kObstacleStart, kObstacleStop };
  double time = 0.0;  // seconds; applied at the first physics step at or after it
  Kind kind = Kind::kKidnap;
  world::Pose2 pose;  // kidnap: where the robot is put
  std::string target; // camera id (camera_off/on) or obstacle name (obstacle_start/stop)
  std::size_t robot = 0;  // kidnap: which robot of the team (YAML `robot: <id>`; default the first)
};
EventConfig parse_event_config(const world::YamlNode& node);
std::string event_kind_name(EventConfig::Kind kind);  // "kidnap", "camera_off", ...

// One robot of the team: its body and marker, its sensors and what drives it.
struct RobotSetup {
  std::string id = "robot";  // [A-Za-z0-9_-]+, unique in the team (the `robot` column, file names)
  RobotConfig robot;
  LaserConfig laser;
  OdometryNoiseConfig odometry;
  ControllerConfig controller;
};

// The marker colours of the team's k-th robot when its entry names none: the
// first wears the default (magenta ahead, green behind), the others pairs of
// saturated colours far from it and from each other (kTeamPaletteSize of
// them, then they repeat; the loader refuses repeats in a team with cameras).
world::MarkerStyle team_marker(std::size_t k);
constexpr std::size_t kTeamPaletteSize = 6;

struct SimulatorConfig {
  world::WorldGeometry world;
  // The team, at least one: a scenario's `robot:` section is a team of one
  // (id "robot"), its `robots:` list a team.
  std::vector<RobotSetup> robots{RobotSetup{}};
  std::vector<ObstacleConfig> obstacles;
  std::vector<EventConfig> events;  // sorted by time (stable)
  std::uint64_t seed = 1;
  double duration_s = 60.0;  // seconds of simulated time
  double physics_hz = 100.0;
};

// Reads robot (or robots), laser, odometry, controller, obstacles, events,
// duration, seed and physics_hz from a scenario mapping; other top-level keys
// belong to the scenario loader and are ignored, and so are a robots entry's
// `init` and `cameras`. Checks poses against `world`: a start or kidnap pose
// whose footprint overlaps a wall, or outside the map, throws; so do two
// robots that start overlapping.
SimulatorConfig parse_simulator_config(const world::YamlNode& scenario_root, const world::WorldGeometry& world);

// Why `position` cannot hold a robot of `radius` (empty when it can):
// "outside the map" or "inside a wall or obstacle".
std::string robot_placement_problem(const world::WorldGeometry& world, const Eigen::Vector2d& position,
                                    double radius);

}  // namespace sim
