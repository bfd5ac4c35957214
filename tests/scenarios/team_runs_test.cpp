// Robot teams end to end (issue 28): robots whose rendered, mounted cameras
// see each other's markers, and localizers that weigh those sightings (eq. 8
// with the other robot's belief). team_symmetric: a lost robot in a world
// identical under a half turn is settled by a robot that knows where it is;
// two robots that stand still and see each other do not grow overconfident;
// a team's run folder names every robot.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "run_folder/events_csv.h"
#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"
#include "shipped_run.h"

namespace scenarios {
namespace {

// The property the scenario asks about: within 0.3 m at the end is the right
// place (the mirror pose is metres away).
constexpr double kRightM = 0.3;

const LocalizerSummary& figures_of(const RunResult& r, const std::string& key) {
  for (std::size_t i = 0; i < r.localizers.size(); ++i)
    if (r.localizers[i] == key) return r.summaries[i];
  throw std::runtime_error("no localizer " + key);
}

TEST(TeamRuns, SymmetricCorridorTheLeadSettlesTheLostRobot) {
  const auto dir = testing_util::scratch_dir("team_symmetric");
  constexpr int kSeeds = 10;
  std::map<std::string, int> right;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const RunResult r = run_shipped("team_symmetric", static_cast<std::uint64_t>(seed), {}, dir);
    for (const char* key : {"lead_laser", "lead_laser+team", "lost_laser", "lost_laser+team"})
      right[key] += figures_of(r, key).final_error_m <= kRightM ? 1 : 0;
  }
  for (const auto& [key, n] : right) std::printf("team_symmetric: %s right in %d of %d seeds\n", key.c_str(), n, kSeeds);
  // The issue's bound: the lost robot's team localizer in at least 9 of 10,
  // and in more seeds than laser alone (which cannot tell the halves).
  EXPECT_GE(right.at("lost_laser+team"), 9);
  EXPECT_GT(right.at("lost_laser+team"), right.at("lost_laser"));
  // The lead knows where it starts; the sightings must not spoil that.
  EXPECT_EQ(right.at("lead_laser+team"), kSeeds);
}

// Two robots 2.5 m apart facing each other, both started where they are,
// standing still for 60 s while each camera sees the other at 5 Hz.
std::string standing_pair(const std::string& gate) {
  return R"(
name: standing_pair
seed: 4
duration: 60
world: {generator: symmetric_corridor}
robots:
  - id: a
    start: [-6.0, 0.0, 0.0]
    init: {mode: pose, pose: [-6.0, 0.0, 0.0], sigma: [0.3, 0.3, 0.1]}
    cameras: [{id: a_cam, position: [0.1, 0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}]
  - id: b
    start: [-3.5, 0.0, 3.14159]
    init: {mode: pose, pose: [-3.5, 0.0, 3.14159], sigma: [0.3, 0.3, 0.1]}
    cameras: [{id: b_cam, position: [0.1, 0, 1.2], yaw_deg: 0, pitch_deg: 20, width: 640, height: 480, hfov_deg: 70, rate: 5}]
localizers:
  - name: laser
  - name: laser+team
    robot_detections: {use: positive)" + gate + R"(}
outputs: {snapshot_times: []}
)";
}

// Each robot's position spread at the end, by "<localizer>@<robot>".
std::map<std::string, double> final_spreads(const std::string& yaml, const std::filesystem::path& dir,
                                            int* sightings) {
  const std::string file = (dir / "standing_pair.yaml").string();
  std::ofstream(file) << yaml;
  RunOptions ro;
  ro.out_dir = (dir / "run").string();
  ro.overwrite = true;
  ro.progress = false;
  run_scenario(load_scenario(file), ro);
  std::map<std::string, double> spread;
  for (const auto& row : run_folder::read_metrics_csv(ro.out_dir + "/metrics.csv"))
    spread[row.localizer + "@" + row.robot] = row.values.position_sd_m;
  *sightings = 0;
  for (const auto& e : run_folder::read_events_csv(ro.out_dir + "/events.csv")) *sightings += e.event.kind == "robot_detection";
  return spread;
}

// Information is not counted twice: 600 sightings of a pair that never moves
// leave both beliefs as wide as their lasers leave them (one exchange), where
// counting every sighting would shrink them far below it.
TEST(TeamRuns, StandingStillSeeingEachOtherDoesNotShrinkTheBeliefs) {
  const auto dir = testing_util::scratch_dir("team_standing");
  int sightings = 0;
  const auto gated = final_spreads(standing_pair(""), dir, &sightings);
  EXPECT_GT(sightings, 500);  // both cameras saw the other nearly every frame
  for (const char* robot : {"@a", "@b"}) {
    const double laser = gated.at(std::string("laser") + robot), team = gated.at(std::string("laser+team") + robot);
    std::printf("robot %s: position spread laser %.3f m, laser+team %.3f m\n", robot, laser, team);
    EXPECT_GT(team, 0.25 * laser) << robot;
  }
  // The same without the gate: every sighting counted, the spread collapses.
  const auto ungated = final_spreads(standing_pair(", min_travel: 0, min_turn: 0"), dir, &sightings);
  for (const char* robot : {"@a", "@b"})
    EXPECT_LT(ungated.at(std::string("laser+team") + robot), 0.25 * gated.at(std::string("laser") + robot)) << robot;
}

// A team's run folder: a trajectory per robot and localizer, a robots
// section in summary.json, the sightings in events.csv.
TEST(TeamRuns, RunFolderNamesEveryRobot) {
  const auto dir = testing_util::scratch_dir("team_folder");
  const RunResult r = run_shipped("team_symmetric", 2, {"duration=6"}, dir);
  const std::filesystem::path run = dir / "run";
  for (const char* f : {"trajectory_lead_laser.tum", "trajectory_lost_laser+team.tum"})
    EXPECT_TRUE(std::filesystem::exists(run / f)) << f;
  EXPECT_FALSE(std::filesystem::exists(run / "trajectory_laser.tum"));
  const run_folder::Summary s = run_folder::read_summary_json((run / "summary.json").string());
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[0].id, "lead");
  ASSERT_EQ(s.robots[1].localizers.size(), 2u);
  EXPECT_EQ(s.robots[1].localizers[1].name, "laser+team");
  ASSERT_NE(s.localizer("lost_laser+team"), nullptr);
  int sightings = 0;
  for (const auto& e : run_folder::read_events_csv((run / "events.csv").string()))
    if (e.event.kind == "robot_detection") {
      ++sightings;
      EXPECT_NE(e.event.detail.find("detector=lead detected=lost"), std::string::npos) << e.event.detail;
    }
  EXPECT_GT(sightings, 20);  // 6 s at 5 Hz, lost ahead of lead's camera
  EXPECT_EQ(r.localizers.size(), 4u);
}

}  // namespace
}  // namespace scenarios
