#include "sim/config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "sim/controllers.h"
#include "world/input_error.h"

namespace sim {
namespace {

using world::YamlNode;

world::Pose2 parse_pose(const YamlNode& n) {
  const std::vector<double> v = n.is_sequence() && n.size() == 3 ? n.as_doubles() : std::vector<double>{};
  if (v.size() != 3) n.fail("expected a pose [x m, y m, theta rad]");
  return {v[0], v[1], v[2]};
}

std::vector<Eigen::Vector2d> parse_points(const YamlNode& n, std::size_t at_least, const std::string& what) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& e : n.elements()) out.push_back(e.as_vec2());
  if (out.size() < at_least) n.fail("expected at least " + std::to_string(at_least) + " " + what);
  return out;
}

world::Color parse_color(const YamlNode& n) {
  if (!n.is_sequence() || n.size() != 3) n.fail("expected a colour [r, g, b] with each 0..255");
  int c[3];
  for (std::size_t i = 0; i < 3; ++i) {
    c[i] = n.at(i).as_int();
    if (c[i] < 0 || c[i] > 255) n.at(i).fail("expected a colour channel 0..255");
  }
  return {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]), static_cast<std::uint8_t>(c[2])};
}

double probability(const YamlNode& n) { return world::in_range(n, 0.0, 1.0); }

// Rates and counts must leave at least one physics step per measurement.
double rate(const YamlNode& n) { return world::in_range(n, 1e-3, 1e4); }

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// A waypoint the robot cannot get within tolerance of would stall the run against a wall.
void check_waypoints(const ControllerConfig& c, const YamlNode& n, const world::WorldGeometry& world, double radius);

}  // namespace

namespace {

const std::vector<std::string> kRobotKeys{"start", "wheel_base", "wheel_radius", "footprint_radius",
                                          "max_wheel_speed", "max_wheel_acceleration", "mass"};

// The body's keys of a `robot:` section or a `robots:` entry (the caller checks for others).
RobotConfig read_robot_keys(const YamlNode& n) {
  RobotConfig c;
  c.start = parse_pose(n["start"]);
  if (auto v = n.child("wheel_base")) c.wheel_base = world::positive(*v);
  if (auto v = n.child("wheel_radius")) c.wheel_radius = world::positive(*v);
  if (auto v = n.child("footprint_radius")) c.description.footprint_radius = world::positive(*v);
  if (auto v = n.child("max_wheel_speed")) c.max_wheel_speed = world::positive(*v);
  if (auto v = n.child("max_wheel_acceleration")) c.max_wheel_acceleration = world::positive(*v);
  if (auto v = n.child("mass")) c.mass = world::positive(*v);
  return c;
}

}  // namespace

RobotConfig parse_robot_config(const YamlNode& n) {
  n.allow_only(kRobotKeys);
  return read_robot_keys(n);
}

world::MarkerStyle team_marker(std::size_t k) {
  // Hues 60 degrees or more apart within a pair, and no two pairs alike; the
  // first is world::MarkerStyle's default.
  static const world::Color kPairs[kTeamPaletteSize][2] = {
      {{235, 20, 235}, {20, 200, 40}},   // magenta / green
      {{245, 130, 0}, {20, 60, 235}},    // orange / blue
      {{230, 220, 0}, {140, 0, 220}},    // yellow / violet
      {{0, 210, 220}, {220, 20, 20}},    // cyan / red
      {{150, 230, 0}, {230, 0, 120}},    // lime / crimson-pink
      {{0, 150, 255}, {255, 90, 0}},     // sky / vermilion
  };
  world::MarkerStyle m;
  m.front_color = kPairs[k % kTeamPaletteSize][0];
  m.back_color = kPairs[k % kTeamPaletteSize][1];
  return m;
}

LaserNoiseConfig parse_laser_noise_config(const YamlNode& n) {
  n.allow_only({"hit_sigma", "short_probability", "short_lambda", "max_probability", "random_probability"});
  LaserNoiseConfig c;
  if (auto v = n.child("hit_sigma")) c.hit_sigma = world::non_negative(*v);
  if (auto v = n.child("short_probability")) c.short_probability = probability(*v);
  if (auto v = n.child("short_lambda")) c.short_lambda = world::positive(*v);
  if (auto v = n.child("max_probability")) c.max_probability = probability(*v);
  if (auto v = n.child("random_probability")) c.random_probability = probability(*v);
  if (c.short_probability + c.max_probability + c.random_probability > 1.0)
    n.fail("expected short_probability + max_probability + random_probability <= 1");
  return c;
}

LaserConfig parse_laser_config(const YamlNode& n) {
  n.allow_only({"enabled", "beam_count", "field_of_view_deg", "range_min", "range_max", "rate", "mount", "noise"});
  LaserConfig c;
  c.enabled = n.get_bool("enabled", c.enabled);
  if (auto v = n.child("beam_count")) {
    c.beam_count = v->as_int();
    if (c.beam_count < 1 || c.beam_count > 100000) v->fail("expected a beam count in [1, 100000]");
  }
  if (auto v = n.child("field_of_view_deg")) c.field_of_view = world::in_range(*v, 0.0, 360.0) * M_PI / 180.0;
  if (auto v = n.child("range_min")) c.range_min = world::non_negative(*v);
  if (auto v = n.child("range_max")) c.range_max = world::positive(*v);
  if (c.range_min >= c.range_max) n.fail("expected range_min < range_max");
  if (auto v = n.child("rate")) c.rate = rate(*v);
  if (auto v = n.child("mount")) c.mount = parse_pose(*v);
  if (auto v = n.child("noise")) c.noise = parse_laser_noise_config(*v);
  return c;
}

OdometryNoiseConfig parse_odometry_config(const YamlNode& n) {
  n.allow_only({"model", "rate", "left_scale_error", "right_scale_error", "slip_sigma", "wheel_base_error",
                "ticks_per_revolution", "alpha1", "alpha2", "alpha3", "alpha4", "faults"});
  OdometryNoiseConfig c;
  if (auto v = n.child("faults")) c.faults = parse_odometry_faults(*v);
  if (auto v = n.child("model")) {
    const std::string m = v->as_string();
    if (m == "encoders") c.model = OdometryNoiseConfig::Model::kEncoders;
    else if (m == "thrun") c.model = OdometryNoiseConfig::Model::kThrun;
    else if (m == "none") c.model = OdometryNoiseConfig::Model::kNone;
    else v->fail("expected one of: encoders, thrun, none");
  }
  if (auto v = n.child("rate")) c.rate = rate(*v);
  const bool encoders = c.model == OdometryNoiseConfig::Model::kEncoders;
  const bool thrun = c.model == OdometryNoiseConfig::Model::kThrun;
  for (const char* key : {"left_scale_error", "right_scale_error", "slip_sigma", "wheel_base_error", "ticks_per_revolution"})
    if (n.has(key) && !encoders) n[key].fail("only valid with model: encoders");
  for (const char* key : {"alpha1", "alpha2", "alpha3", "alpha4"})
    if (n.has(key) && !thrun) n[key].fail("only valid with model: thrun");
  EncoderNoiseConfig& e = c.encoders;
  if (auto v = n.child("left_scale_error")) e.left_scale_error = world::in_range(*v, -0.5, 0.5);
  if (auto v = n.child("right_scale_error")) e.right_scale_error = world::in_range(*v, -0.5, 0.5);
  if (auto v = n.child("slip_sigma")) e.slip_sigma = world::non_negative(*v);
  if (auto v = n.child("wheel_base_error")) e.wheel_base_error = world::in_range(*v, -0.5, 0.5);
  if (auto v = n.child("ticks_per_revolution")) {
    e.ticks_per_revolution = v->as_int();
    if (e.ticks_per_revolution < 0) v->fail("expected ticks >= 0 (0: continuous)");
  }
  ThrunOdometryNoiseConfig& t = c.thrun;
  if (auto v = n.child("alpha1")) t.rotation_noise_from_rotation = world::non_negative(*v);
  if (auto v = n.child("alpha2")) t.rotation_noise_from_translation = world::non_negative(*v);
  if (auto v = n.child("alpha3")) t.translation_noise_from_translation = world::non_negative(*v);
  if (auto v = n.child("alpha4")) t.translation_noise_from_rotation = world::non_negative(*v);
  return c;
}

ControllerConfig parse_controller_config(const YamlNode& n) {
  n.allow_only({"type", "speed", "waypoint_tolerance", "heading_gain", "waypoints", "loop", "polygon", "spacing",
                "margin", "direction_deg", "segments", "steps"});
  ControllerConfig c;
  const YamlNode type = n["type"];
  const std::string t = type.as_string();
  if (t == "none") c.type = ControllerConfig::Type::kNone;
  else if (t == "waypoints") c.type = ControllerConfig::Type::kWaypoints;
  else if (t == "zigzag") c.type = ControllerConfig::Type::kZigzag;
  else if (t == "scripted") c.type = ControllerConfig::Type::kScripted;
  else if (t == "sequence") c.type = ControllerConfig::Type::kSequence;
  else type.fail("expected one of: none, waypoints, zigzag, scripted, sequence");
  auto only_for = [&](const char* key, ControllerConfig::Type wanted, const char* name) {
    if (n.has(key) && c.type != wanted) n[key].fail(std::string("only valid with type: ") + name);
  };
  only_for("waypoints", ControllerConfig::Type::kWaypoints, "waypoints");
  only_for("loop", ControllerConfig::Type::kWaypoints, "waypoints");
  for (const char* k : {"polygon", "spacing", "margin", "direction_deg"}) only_for(k, ControllerConfig::Type::kZigzag, "zigzag");
  only_for("segments", ControllerConfig::Type::kScripted, "scripted");
  only_for("steps", ControllerConfig::Type::kSequence, "sequence");
  if (c.type == ControllerConfig::Type::kSequence) {
    for (const char* k : {"speed", "waypoint_tolerance", "heading_gain"})
      if (n.has(k)) n[k].fail("not valid for type: sequence (give it to each step)");
    const YamlNode steps = n["steps"];
    for (const auto& step : steps.elements()) c.steps.push_back(parse_controller_config(step));
    if (c.steps.empty()) steps.fail("expected at least one controller step");
  }
  if (auto v = n.child("speed")) c.speed = world::positive(*v);
  if (auto v = n.child("waypoint_tolerance")) c.waypoint_tolerance = world::positive(*v);
  if (auto v = n.child("heading_gain")) c.heading_gain = world::positive(*v);
  if (c.type == ControllerConfig::Type::kWaypoints) c.waypoints = parse_points(n["waypoints"], 1, "waypoints [x, y]");
  c.loop = n.get_bool("loop", c.loop);
  if (c.type == ControllerConfig::Type::kZigzag) {
    const YamlNode poly = n["polygon"];
    c.polygon = parse_points(poly, 3, "polygon vertices [x, y]");
    if (!world::is_simple_polygon(c.polygon)) poly.fail("expected a simple polygon (no crossing edges, non-zero area)");
  }
  if (auto v = n.child("spacing")) c.zigzag_spacing = world::positive(*v);
  if (auto v = n.child("margin")) c.zigzag_margin = world::non_negative(*v);
  if (auto v = n.child("direction_deg")) c.zigzag_direction = v->as_double() * M_PI / 180.0;
  if (c.type == ControllerConfig::Type::kScripted) {
    const YamlNode segs = n["segments"];
    for (const auto& s : segs.elements()) {
      s.allow_only({"duration", "left", "right"});
      c.segments.push_back({world::positive(s["duration"]), s["left"].as_double(), s["right"].as_double()});
    }
    if (c.segments.empty()) segs.fail("expected at least one segment {duration, left, right}");
  }
  return c;
}

ObstacleConfig parse_obstacle_config(const YamlNode& n) {
  n.allow_only({"name", "shape", "radius", "size", "yaw", "height", "color", "waypoints", "speed", "mode",
                "moving_at_start"});
  ObstacleConfig c;
  c.name = n["name"].as_string();
  if (auto v = n.child("shape")) {
    const std::string s = v->as_string();
    if (s == "circle") c.shape = ObstacleConfig::Shape::kCircle;
    else if (s == "box") c.shape = ObstacleConfig::Shape::kBox;
    else v->fail("expected one of: circle, box");
  }
  if (n.has("radius") && c.shape != ObstacleConfig::Shape::kCircle) n["radius"].fail("only valid with shape: circle");
  if (n.has("size") && c.shape != ObstacleConfig::Shape::kBox) n["size"].fail("only valid with shape: box");
  if (auto v = n.child("radius")) c.radius = world::positive(*v);
  if (auto v = n.child("size")) {
    c.size = v->as_vec2();
    if (!(c.size.x() > 0 && c.size.y() > 0)) v->fail("expected a size [width, depth] with both > 0");
  }
  c.yaw = n.get_double("yaw", c.yaw);
  if (auto v = n.child("height")) c.height = world::positive(*v);
  if (auto v = n.child("color")) c.color = parse_color(*v);
  c.waypoints = parse_points(n["waypoints"], 2, "waypoints [x, y]");
  if (auto v = n.child("speed")) c.speed = world::positive(*v);
  if (auto v = n.child("mode")) {
    const std::string m = v->as_string();
    if (m == "loop") c.mode = ObstacleConfig::Mode::kLoop;
    else if (m == "ping_pong") c.mode = ObstacleConfig::Mode::kPingPong;
    else v->fail("expected one of: loop, ping_pong");
  }
  c.moving_at_start = n.get_bool("moving_at_start", c.moving_at_start);
  return c;
}

std::string event_kind_name(EventConfig::Kind kind) {
  switch (kind) {
    case EventConfig::Kind::kKidnap: return "kidnap";
    case EventConfig::Kind::kCameraOff: return "camera_off";
    case EventConfig::Kind::kCameraOn: return "camera_on";
    case EventConfig::Kind::kObstacleStart: return "obstacle_start";
    case EventConfig::Kind::kObstacleStop: return "obstacle_stop";
  }
  return "";
}

EventConfig parse_event_config(const YamlNode& n) {
  n.allow_only({"time", "kind", "pose", "camera", "obstacle", "robot"});
  EventConfig c;
  c.time = world::non_negative(n["time"]);
  const YamlNode kind = n["kind"];
  const std::string k = kind.as_string();
  bool found = false;
  for (auto candidate : {EventConfig::Kind::kKidnap, EventConfig::Kind::kCameraOff, EventConfig::Kind::kCameraOn,
                         EventConfig::Kind::kObstacleStart, EventConfig::Kind::kObstacleStop})
    if (event_kind_name(candidate) == k) c.kind = candidate, found = true;
  if (!found) kind.fail("expected one of: kidnap, camera_off, camera_on, obstacle_start, obstacle_stop");
  const char* needed = c.kind == EventConfig::Kind::kKidnap ? "pose"
                       : (c.kind == EventConfig::Kind::kCameraOff || c.kind == EventConfig::Kind::kCameraOn) ? "camera"
                                                                                                            : "obstacle";
  for (const char* key : {"pose", "camera", "obstacle"})
    if (n.has(key) && std::string(key) != needed) n[key].fail("not valid for kind: " + k + " (it takes " + needed + ")");
  if (c.kind == EventConfig::Kind::kKidnap) c.pose = parse_pose(n["pose"]);
  else c.target = n[needed].as_string();
  return c;
}

namespace {

void check_waypoints(const ControllerConfig& c, const YamlNode& n, const world::WorldGeometry& world, double radius) {
  const double clearance = std::max(0.0, radius - c.waypoint_tolerance);
  for (std::size_t i = 0; i < c.waypoints.size(); ++i) {
    const std::string problem = robot_placement_problem(world, c.waypoints[i], clearance);
    if (!problem.empty()) n["waypoints"].at(i).fail("expected a waypoint the robot can reach, but it is " + problem);
  }
  if (c.type == ControllerConfig::Type::kZigzag) {
    // The sweep runs straight between its turn points: check along each leg, every 5 cm.
    const auto turns = zigzag_waypoints(c.polygon, c.zigzag_spacing, c.zigzag_margin, c.zigzag_direction);
    for (std::size_t i = 0; i + 1 < turns.size(); ++i) {
      const int samples = 1 + static_cast<int>((turns[i + 1] - turns[i]).norm() / 0.05);
      for (int k = 0; k <= samples; ++k) {
        const Eigen::Vector2d p = turns[i] + (turns[i + 1] - turns[i]) * (static_cast<double>(k) / samples);
        const std::string problem = robot_placement_problem(world, p, clearance);
        if (problem.empty()) continue;
        std::ostringstream os;
        os << "expected a polygon the robot can sweep, but its zig-zag passes (" << p.x() << ", " << p.y()
           << "), " << problem;
        n["polygon"].fail(os.str());
      }
    }
  }
  for (std::size_t i = 0; i < c.steps.size(); ++i) check_waypoints(c.steps[i], n["steps"].at(i), world, radius);
}

}  // namespace

std::string robot_placement_problem(const world::WorldGeometry& world, const Eigen::Vector2d& p, double radius) {
  const world::Bounds b = world.bounds();
  if ((p.array() < b.min.array()).any() || (p.array() > b.max.array()).any()) return "outside the map";
  for (const auto& f : world.footprints()) {
    bool overlaps = world::point_in_polygon(p, f.vertices);
    for (std::size_t i = 0; i < f.vertices.size() && !overlaps; ++i)
      overlaps = distance_to_segment(p, f.vertices[i], f.vertices[(i + 1) % f.vertices.size()]) < radius;
    if (overlaps) return "inside a wall or obstacle";
  }
  return "";
}

namespace {

bool valid_robot_id(const std::string& s) {
  if (s.empty()) return false;
  for (char ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') return false;
  return true;
}

// A `robots:` entry: its id, body and marker, and its own laser, odometry and
// controller (the top-level laser and odometry where it has none). `init` and
// `cameras` belong to the scenario loader.
RobotSetup parse_team_robot(const YamlNode& n, std::size_t k, const RobotSetup& defaults) {
  n.expect_map();
  std::vector<std::string> keys = kRobotKeys;
  for (const char* key : {"id", "marker", "laser", "odometry", "controller", "init", "cameras"}) keys.push_back(key);
  n.allow_only(keys);
  RobotSetup r = defaults;
  r.id = n["id"].as_string();
  if (!valid_robot_id(r.id)) n["id"].fail("expected an id of letters, digits, '_' or '-'");
  r.robot = read_robot_keys(n);
  r.robot.description.marker = team_marker(k);
  if (auto m = n.child("marker")) {
    m->expect_map();
    m->allow_only({"front_color", "back_color"});
    if (auto v = m->child("front_color")) r.robot.description.marker.front_color = parse_color(*v);
    if (auto v = m->child("back_color")) r.robot.description.marker.back_color = parse_color(*v);
  }
  if (auto v = n.child("laser")) r.laser = parse_laser_config(*v);
  if (auto v = n.child("odometry")) r.odometry = parse_odometry_config(*v);
  r.controller = ControllerConfig{};
  if (auto v = n.child("controller")) r.controller = parse_controller_config(*v);
  return r;
}

}  // namespace

SimulatorConfig parse_simulator_config(const YamlNode& root, const world::WorldGeometry& world) {
  root.expect_map();
  SimulatorConfig c;
  c.world = world;
  auto check_pose = [&](const world::Pose2& pose, const YamlNode& where, double radius) {
    const std::string problem = robot_placement_problem(world, pose.translation(), radius);
    if (!problem.empty()) {
      std::ostringstream os;
      os << "expected a pose where the robot (radius " << radius << " m) fits, but (" << pose.x << ", " << pose.y
         << ") is " << problem;
      where.fail(os.str());
    }
  };
  RobotSetup defaults;
  if (auto v = root.child("laser")) defaults.laser = parse_laser_config(*v);
  if (auto v = root.child("odometry")) defaults.odometry = parse_odometry_config(*v);
  if (root.has("robots")) {
    if (root.has("robot")) root["robot"].fail("expected robot (one robot) or robots (a team), not both");
    if (root.has("controller")) root["controller"].fail("with robots, each entry has its own controller");
    const YamlNode team = root["robots"];
    if (!team.is_sequence() || team.size() == 0) team.fail("expected a list of at least one robot {id, start, ...}");
    c.robots.clear();
    for (std::size_t k = 0; k < team.size(); ++k) {
      const YamlNode e = team.at(k);
      c.robots.push_back(parse_team_robot(e, k, defaults));
      const RobotSetup& r = c.robots.back();
      check_pose(r.robot.start, e["start"], r.robot.description.footprint_radius);
      if (auto v = e.child("controller"))
        check_waypoints(r.controller, *v, world, r.robot.description.footprint_radius);
      for (std::size_t j = 0; j < k; ++j) {
        const RobotSetup& other = c.robots[j];
        if (other.id == r.id) e["id"].fail("expected a unique robot id, '" + r.id + "' is taken");
        const double apart = (other.robot.start.translation() - r.robot.start.translation()).norm();
        if (apart < other.robot.description.footprint_radius + r.robot.description.footprint_radius)
          e["start"].fail("expected a start clear of robot '" + other.id + "' (they would overlap)");
      }
    }
  } else {
    RobotSetup& r = c.robots.front();
    r.laser = defaults.laser;
    r.odometry = defaults.odometry;
    const YamlNode robot = root["robot"];
    r.robot = parse_robot_config(robot);
    check_pose(r.robot.start, robot["start"], r.robot.description.footprint_radius);
    if (auto v = root.child("controller")) {
      r.controller = parse_controller_config(*v);
      check_waypoints(r.controller, *v, world, r.robot.description.footprint_radius);
    }
  }
  if (auto v = root.child("obstacles"))
    for (const auto& e : v->elements()) {
      c.obstacles.push_back(parse_obstacle_config(e));
      for (std::size_t i = 0; i + 1 < c.obstacles.size(); ++i)
        if (c.obstacles[i].name == c.obstacles.back().name) e["name"].fail("expected a unique obstacle name");
    }
  if (auto v = root.child("events"))
    for (const auto& e : v->elements()) {
      c.events.push_back(parse_event_config(e));
      const EventConfig& ev = c.events.back();
      if (ev.kind == EventConfig::Kind::kKidnap) {
        if (auto who = e.child("robot")) {
          const std::string id = who->as_string();
          std::size_t k = 0;
          while (k < c.robots.size() && c.robots[k].id != id) ++k;
          if (k == c.robots.size()) who->fail("expected the id of a robot in robots, got '" + id + "'");
          c.events.back().robot = k;
        }
        check_pose(ev.pose, e["pose"], c.robots[c.events.back().robot].robot.description.footprint_radius);
      } else if (e.has("robot")) {
        e["robot"].fail("goes with kind: kidnap");
      }
      if (ev.kind == EventConfig::Kind::kObstacleStart || ev.kind == EventConfig::Kind::kObstacleStop) {
        const bool known = std::any_of(c.obstacles.begin(), c.obstacles.end(),
                                       [&](const ObstacleConfig& o) { return o.name == ev.target; });
        if (!known) e["obstacle"].fail("expected the name of an obstacle in 'obstacles'");
      }
    }
  std::stable_sort(c.events.begin(), c.events.end(),
                   [](const EventConfig& a, const EventConfig& b) { return a.time < b.time; });
  if (auto v = root.child("duration")) c.duration_s = world::positive(*v);
  if (auto v = root.child("physics_hz")) c.physics_hz = world::in_range(*v, 10.0, 10000.0);
  if (auto v = root.child("seed")) {
    const std::string s = v->as_string();
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
      v->fail("expected a seed: a whole number in [0, 10^19)");
    c.seed = std::stoull(s);
  }
  for (const RobotSetup& r : c.robots)
    if (r.laser.rate > c.physics_hz || r.odometry.rate > c.physics_hz)
      (root.has("physics_hz") ? root["physics_hz"] : root).fail("expected physics_hz >= the laser and odometry rates");
  return c;
}

}  // namespace sim
