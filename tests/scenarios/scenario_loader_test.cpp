#include "scenarios/scenario.h"

#include <gtest/gtest.h>

#include "shared_data.h"
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "scenarios/log_source.h"
#include "world/input_error.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
using scenarios::load_scenario;

namespace {

const char* kMinimal =
    "name: t\nworld: {generator: corridor, params: {length: 10, width: 2}}\nrobot: {start: [0, 0, 0]}\n"
    "localizers:\n  - {name: a}\n";

fs::path write_scenario(const std::string& name, const std::string& text) {
  const fs::path dir = testing_util::scratch_dir("loader_test");
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

world::InputError error_of(const std::string& text, const scenarios::LoadOptions& o = {}) {
  const fs::path p = write_scenario("bad.yaml", text);
  try {
    load_scenario(p.string(), o);
  } catch (const world::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return world::InputError("", 0, "", "");
}

}  // namespace

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(DSMCL_SOURCE_DIR) / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const auto s = load_scenario(e.path().string());
    EXPECT_FALSE(s.localizers.empty());
    if (!s.log) {
      EXPECT_GT(s.duration_s, 0.0);  // a log's is its span, known once it is opened
    }
    EXPECT_GT(s.map->count(world::OccupancyGrid::kFree), 0u);
    ++n;
  }
  EXPECT_GE(n, 3);
}

// A localizer file for `dsmcl replay --localizer` is one entry of a
// scenario's localizers list: the same keys work in both places.
TEST(ScenarioLoader, ShippedLocalizerFilesWorkAsScenarioEntries) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(fs::path(DSMCL_SOURCE_DIR) / "scenarios" / "localizers")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const YAML::Node entry = YAML::LoadFile(e.path().string());
    YAML::Node scenario = YAML::Load(kMinimal);
    scenario["localizers"][0] = entry;
    YAML::Emitter out;
    out << scenario;
    const auto s = load_scenario(write_scenario("with_localizer.yaml", out.c_str()).string());
    ASSERT_EQ(s.localizers.size(), 1u);
    EXPECT_EQ(s.localizers[0].name, entry["name"].as<std::string>());
    if (entry["likelihood_field"] && entry["likelihood_field"]["max_beams"]) {
      EXPECT_EQ(s.localizers[0].config.likelihood_field.max_beams, entry["likelihood_field"]["max_beams"].as<int>());
    }
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(ScenarioLoader, MinimalScenarioGetsDefaults) {
  const auto s = load_scenario(write_scenario("min.yaml", kMinimal).string());
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.duration_s, 60.0);
  ASSERT_EQ(s.localizers.size(), 1u);
  EXPECT_EQ(s.localizers[0].init.mode, scenarios::InitSpec::Mode::kGlobal);
  EXPECT_DOUBLE_EQ(s.map->resolution(), 0.05);
}

TEST(ScenarioLoader, OverridesAndSeed) {
  scenarios::LoadOptions o;
  o.overrides = {"duration=12.5", "localizers.0.max_particles=3210", "world.resolution=0.1"};
  o.seed = 99;
  const auto s = load_scenario(write_scenario("ov.yaml", kMinimal).string(), o);
  EXPECT_DOUBLE_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.localizers[0].config.max_particles, 3210u);
  EXPECT_DOUBLE_EQ(s.map->resolution(), 0.1);
  EXPECT_EQ(s.seed, 99u);
  // An override is validated like the file.
  o.overrides = {"localizers.0.max_partcles=5"};
  EXPECT_NE(std::string(error_of(kMinimal, o).what()).find("max_partcles"), std::string::npos);
}

// The value an override wrote has no line in the file: its errors name the
// override, not the file; the file's own errors keep file and line.
TEST(ScenarioLoader, OverrideErrorsNameTheOverride) {
  scenarios::LoadOptions o;
  o.overrides = {"localizers.0.max_partcles=5"};
  world::InputError e = error_of(kMinimal, o);
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.key(), "localizers.0.max_partcles=5");
  EXPECT_NE(e.expected().find("unknown key"), std::string::npos);
  o.overrides = {"duration=-3"};
  e = error_of(kMinimal, o);
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.key(), "duration=-3");
  o.overrides = {"localizers.0.likelihood_field={hit_stdev: 1}"};
  e = error_of(kMinimal, o);
  EXPECT_EQ(e.file(), "--set");
  EXPECT_NE(e.expected().find("'localizers[0].likelihood_field.hit_stdev': unknown key"), std::string::npos);
  // A good override does not take the blame for the file's own mistake.
  o.overrides = {"duration=3"};
  e = error_of(std::string(kMinimal) + "colour: red\n", o);
  EXPECT_NE(e.file(), "--set");
  EXPECT_EQ(e.line(), 6);
}

TEST(ScenarioLoader, ErrorsNameFileLineAndKey) {
  auto e = error_of(std::string(kMinimal) + "colour: red\n");
  EXPECT_EQ(e.key(), "colour");
  EXPECT_EQ(e.line(), 6);
  e = error_of(std::string(kMinimal) + "name: again\n");
  EXPECT_NE(std::string(e.what()).find("duplicate"), std::string::npos);
  e = error_of("name: t\nworld: {generator: corridor}\nrobot: {start: [0, 0, 0]}\nlocalizers: []\n");
  EXPECT_EQ(e.key(), "localizers");
  e = error_of("name: t\nworld: {generator: corridor}\nrobot: {start: [0, 0, 0]}\n"
               "localizers:\n  - {name: a}\n  - {name: a}\n");
  EXPECT_EQ(e.key(), "localizers[1].name");
  e = error_of("name: t\nworld: {file: missing_world.yaml}\nrobot: {start: [0, 0, 0]}\nlocalizers: [{name: a}]\n");
  EXPECT_NE(std::string(e.what()).find("missing_world.yaml"), std::string::npos);
  e = error_of("name: t\nworld: {generator: corridor, params: {length: 10, width: 2}}\nrobot: {start: [5.0, 0, 0]}\n"
               "localizers: [{name: a}]\n");
  EXPECT_EQ(e.key(), "robot.start");  // inside the end wall
  e = error_of("name: t\nworld: {generator: corridor}\nrobot: {start: [0, 0, 0]}\nlocalizers: [{name: a}]\n"
               "init: {mode: pose, pose: [40, 0, 0]}\n");
  EXPECT_EQ(e.key(), "init.pose");
  e = error_of("name: t\nworld: {generator: corridor, map: x.yaml}\nrobot: {start: [0, 0, 0]}\nlocalizers: [{name: a}]\n");
  EXPECT_EQ(e.key(), "world");
  e = error_of("name: 't/x'\nworld: {generator: corridor}\nrobot: {start: [0, 0, 0]}\nlocalizers: [{name: a}]\n");
  EXPECT_EQ(e.key(), "name");
  e = error_of("name: t\nworld: {generator: corridor}\nrobot: {start: [0, 0, 0]}\nlocalizers: [{name: a, max_particles: lots}]\n");
  EXPECT_EQ(e.key(), "localizers[0].max_particles");
}

TEST(ScenarioLoader, MapServerWorld) {
  const std::string map = std::string(DSMCL_SHARED_DIR) + "/data/real/uob_lgfloor/lgfloor.yaml";
  DSMCL_REQUIRE_SHARED_FILE(map);
  const auto s = load_scenario(
      write_scenario("map.yaml", "name: uob\nworld: {map: " + map +
                                     "}\nrobot: {start: [13.0, 13.0, 0]}\nlocalizers: [{name: a}]\n")
          .string());
  EXPECT_DOUBLE_EQ(s.map->resolution(), 0.05);
  EXPECT_FALSE(s.geometry.boxes.empty());
}

// A run over a recorded log is a scenario with a log source: the map comes
// from the source, the simulator's keys are refused by name, and `init:
// {mode: first}` waits for the log (open_log).
TEST(ScenarioLoader, LogSourceScenario) {
  const fs::path dir = testing_util::scratch_dir("loader_log_source");
  std::ofstream(dir / "m.pgm") << "P2\n4 3\n255\n254 254 254 254\n254 254 254 254\n254 254 254 254\n";
  std::ofstream(dir / "m.yaml") << "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(dir / "r.log") << "ODOM 0 0 0 0 0 0 1.0 h 1.0\nTRUEPOS 0.5 0.5 0 0 0 0 1.0 h 1.0\n";
  const fs::path p = write_scenario(
      "log.yaml", "name: replayed\nseed: 4\nsource: {log: " + (dir / "r.log").string() + ", map: " +
                      (dir / "m.yaml").string() + ", options: {range_max: 30}}\n"
                      "init: {mode: first}\nlocalizers:\n  - {name: a}\n");
  scenarios::Scenario s = load_scenario(p.string());
  ASSERT_TRUE(s.log.has_value());
  EXPECT_EQ(s.seed, 4u);
  EXPECT_EQ(s.map->width(), 4);
  EXPECT_EQ(std::get<sim::CarmenLogOptions>(s.log->player).range_max, 30.0);
  EXPECT_EQ(s.localizers.at(0).init.mode, scenarios::InitSpec::Mode::kFirstReference);
  scenarios::OpenedLog log = scenarios::open_log(s);
  EXPECT_EQ(log.stream->size(), 2u);
  EXPECT_EQ(s.localizers.at(0).init.mode, scenarios::InitSpec::Mode::kPose);
  EXPECT_EQ(s.localizers.at(0).init.pose.translation(), Eigen::Vector2d(0.5, 0.5));

  const std::string source = "source: {log: " + (dir / "r.log").string() + ", map: " + (dir / "m.yaml").string() + "}\n";
  EXPECT_NE(std::string(error_of("name: t\n" + source + "world: {generator: office}\nlocalizers: [{name: a}]\n").what())
                .find("goes with the simulator"),
            std::string::npos);
  EXPECT_EQ(error_of("name: t\n" + source + "localizers: [{name: a}]\nrobot: {start: [0, 0, 0]}\n").key(), "robot");
  EXPECT_EQ(error_of("name: t\n" + source + "localizers: [{name: a}]\n" + "outputs: {frames: maybe}\n").key(),
            "outputs.frames");
  EXPECT_EQ(error_of("name: t\nsource: {log: " + (dir / "r.log").string() + "}\nlocalizers: [{name: a}]\n").key(),
            "source.map");
  EXPECT_EQ(error_of("name: t\n" + source.substr(0, source.size() - 2) + ", bogus: 1}\nlocalizers: [{name: a}]\n").key(),
            "source.bogus");
  // A missing log, and a marker detector for a CARMEN log (its CAMDET lines are
  // detections already), are the scenario's keys.
  EXPECT_EQ(error_of("name: t\nsource: {log: " + (dir / "none.log").string() + ", map: " + (dir / "m.yaml").string() +
                     "}\nlocalizers: [{name: a}]\n").key(),
            "source.log");
  EXPECT_EQ(error_of("name: t\n" + source.substr(0, source.size() - 2) + ", marker: d.yml}\nlocalizers: [{name: a}]\n").key(),
            "source.marker");
  // `first` needs a log.
  EXPECT_EQ(error_of(std::string(kMinimal) + "init: {mode: first}\n").key(), "init.mode");
}

// A ROS 2 bag as the source: a .mcap, a .db3 or a bag folder (metadata.yaml),
// the ROS 2 player's options (topics picked by type unless named).
TEST(ScenarioLoader, Ros2BagSource) {
  const fs::path dir = testing_util::scratch_dir("loader_ros2_source");
  std::ofstream(dir / "m.pgm") << "P2\n2 2\n255\n254 254\n254 254\n";
  std::ofstream(dir / "m.yaml") << "image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  std::ofstream(dir / "r.mcap") << "\x89MCAP0\r\n";
  fs::create_directories(dir / "bag");
  std::ofstream(dir / "bag" / "metadata.yaml") << "rosbag2_bagfile_information: {}\n";
  const auto source = [&](const std::string& log, const std::string& more) {
    return "name: t\nsource: {log: " + log + ", map: " + (dir / "m.yaml").string() + more + "}\nlocalizers: [{name: a}]\n";
  };
  for (const std::string& log : {(dir / "r.mcap").string(), (dir / "bag").string()}) {
    SCOPED_TRACE(log);
    const scenarios::Scenario s = load_scenario(write_scenario("r2.yaml", source(log, "")).string());
    const auto& o = std::get<sim::Ros2BagOptions>(s.log->player);
    EXPECT_EQ(o.scan_topic, "");  // by type
    EXPECT_EQ(o.odometry_topic, "");
  }
  const scenarios::Scenario named = load_scenario(
      write_scenario("r2.yaml", source((dir / "r.mcap").string(), ", options: {scan_topic: /front, reference_topic: /gt}"))
          .string());
  EXPECT_EQ(std::get<sim::Ros2BagOptions>(named.log->player).scan_topic, "/front");
  EXPECT_EQ(std::get<sim::Ros2BagOptions>(named.log->player).reference_topic, "/gt");
  EXPECT_EQ(error_of(source((dir / "r.mcap").string(), ", options: {scan_topics: /x}")).key(), "source.options.scan_topics");
  // A bag's cameras are its image topics: a calibration file and a marker detector for them.
  const scenarios::Scenario cams = load_scenario(
      write_scenario("r2.yaml", source((dir / "r.mcap").string(), ", calibration: c.yaml, marker: d.yml")).string());
  EXPECT_EQ(fs::path(cams.log->calibration).filename(), "c.yaml");
  EXPECT_EQ(fs::path(cams.log->marker).filename(), "d.yml");
  EXPECT_EQ(error_of(source((dir / "none.mcap").string(), "")).key(), "source.log");
}

// A team: robots with their own init and mounted cameras, and the loader's
// checks on what only a team has.
const char* kTeam =
    "name: t\nworld: {generator: corridor, params: {length: 10, width: 2}}\n"
    "robots:\n"
    "  - {id: a, start: [-2, 0, 0], init: {mode: pose, pose: [-2, 0, 0]},\n"
    "     cameras: [{id: a_cam, position: [0.1, 0, 1.2], yaw_deg: 0, pitch_deg: 20}]}\n"
    "  - {id: b, start: [2, 0, 0]}\n"
    "localizers:\n  - {name: laser}\n  - {name: laser+team, robot_detections: {use: positive, min_travel: 1}}\n";

TEST(ScenarioLoader, TeamWithInitsCamerasAndRobotDetections) {
  const scenarios::Scenario s = load_scenario(write_scenario("team.yaml", kTeam).string());
  ASSERT_TRUE(s.team());
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[1].id, "b");
  ASSERT_TRUE(s.robots[0].init.has_value());
  EXPECT_EQ(s.robots[0].init->mode, scenarios::InitSpec::Mode::kPose);
  EXPECT_FALSE(s.robots[1].init.has_value());
  ASSERT_EQ(s.robots[0].cameras.size(), 1u);
  EXPECT_EQ(s.robots[0].cameras[0].mounted_on, std::optional<std::size_t>(0));
  EXPECT_TRUE(s.cameras.empty());  // mounted cameras are the robot's, not the fixed list
  EXPECT_FALSE(s.localizers[0].robots.positive);
  EXPECT_TRUE(s.localizers[1].robots.positive);
  EXPECT_EQ(s.localizers[1].robots.gate.min_travel_m, 1.0);
  // A lone robot is a team of one, id "robot".
  const scenarios::Scenario lone = load_scenario(write_scenario("lone.yaml", kMinimal).string());
  EXPECT_FALSE(lone.team());
  EXPECT_EQ(lone.robots.at(0).id, "robot");
}

TEST(ScenarioLoader, TeamErrorsNameTheKey) {
  const std::string team = kTeam;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = team;
    t.replace(t.find(from), from.size(), to);
    return error_of(t);
  };
  EXPECT_EQ(with("robot_detections: {use: positive", "robot_detections: {use: always").key(),
            "localizers[1].robot_detections.use");
  EXPECT_EQ(with("{id: b, start: [2, 0, 0]}", "{id: b, start: [2, 0, 0], cameras: [{id: a_cam, position: [0, 0, 1], "
                                              "yaw_deg: 0, pitch_deg: 20}]}")
                .key(),
            "robots[1].cameras[0].id");  // camera ids are the team's
  EXPECT_EQ(with("pitch_deg: 20}", "pitch_deg: -30}").key(), "robots[0].cameras[0]");  // looks at the sky
  EXPECT_EQ(with("pitch_deg: 20}", "pitch_deg: 20, calibration: online}").key(), "robots[0].cameras[0].calibration");
  EXPECT_EQ(with("init: {mode: pose, pose: [-2, 0, 0]}", "init: {mode: first}").key(), "robots[0].init.mode");
}
