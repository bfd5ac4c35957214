#include "scenarios/recorder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_folder/events_csv.h"
#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "run_folder/text.h"
#include "run_folder/timing_json.h"
#include "run_folder/trajectory_tum.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::stringstream ss;
  ss << std::ifstream(p).rdbuf();
  return ss.str();
}
}  // namespace

TEST(Recorder, WritesTheRunFolderContract) {
  const fs::path dir = testing_util::scratch_dir("recorder_test") / "run";
  fs::remove_all(dir);
  scenarios::RunRecorder rec(dir.string(), {"demo", "demo.yaml", 7, "test source", {"a", "b"}, 0.0, {}, {}, false});
  // While running: summary says incomplete, metrics has its header, streams are partial.
  EXPECT_NE(slurp(dir / "summary.json").find("\"complete\": false"), std::string::npos);
  scenarios::MetricsRow r;
  r.t = 0.1;
  r.truth = {1, 2, 0.5};
  r.estimate = {1.1, 2, 0.5};
  r.error_m = 0.1;
  r.particles = 10;
  r.neff = 9.5;
  r.position_sd_m = 0.25;
  r.beams_within_10cm = 0.8125;
  rec.add_row(0, r);
  rec.add_row(1, r);
  // Rows are on disk as they are added (a run killed outright keeps them), under the temporary name.
  EXPECT_NE(slurp(dir / "metrics.csv.partial").find("0.100000,a,1.000000,2.000000,0.500000,1.100000"), std::string::npos);
  EXPECT_NE(slurp(dir / "metrics.csv.partial").find(",10,9.50,0.250000,0.8125,robot\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "metrics.csv"));
  rec.add_event({0.2, "kidnap", "robot", 3.0, 4.0, "to (3, 4)"});
  rec.add_detection(world::Detection{0.3, "cam1", {5, 6}, Eigen::Matrix2d::Identity() * 0.01, {320, 240}}, 0.3);
  EXPECT_TRUE(fs::exists(dir / "events.csv.partial"));
  rec.finish(1.0, 0.5);

  const std::string metrics = slurp(dir / "metrics.csv");
  EXPECT_EQ(metrics.substr(0, metrics.find('\n')),
            "t,localizer,true_x,true_y,true_theta,est_x,est_y,est_theta,error_m,error_theta_deg,sample_error_m,particles,neff,"
            "position_sd_m,beams_within_10cm,robot");
  const std::string events = slurp(dir / "events.csv");
  EXPECT_EQ(events.substr(0, events.find('\n')), "t,kind,source,x,y,detail");
  EXPECT_NE(events.find("0.200000,kidnap,robot,3.000000,4.000000,\"to (3, 4)\""), std::string::npos);
  EXPECT_NE(events.find("detection,cam1,5.000000,6.000000"), std::string::npos);
  EXPECT_EQ(slurp(dir / "trajectory_a.tum"), run_folder::tum_line(0.1, {1.1, 2, 0.5}));
  const std::string summary = slurp(dir / "summary.json");
  EXPECT_NE(summary.find("\"complete\": true"), std::string::npos);
  EXPECT_NE(summary.find("\"seed\": 7"), std::string::npos);
  EXPECT_NE(summary.find("\"a\": {\"converged_at_s\": 0.100000"), std::string::npos);
  EXPECT_NE(summary.find("\"kidnap_at_s\": 0.200000"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "events.csv.partial"));
  EXPECT_FALSE(fs::exists(dir / "metrics.csv.partial"));
  // No wall-clock figure in summary.json (the same run gives the same bytes): they are in timing.json.
  EXPECT_EQ(summary.find("wall_seconds"), std::string::npos);
  EXPECT_NE(slurp(dir / "timing.json").find("\"wall_seconds\": 0.500000"), std::string::npos);

  // The folder reads back through the schema's readers.
  const run_folder::Summary read = run_folder::read_summary_json((dir / "summary.json").string());
  EXPECT_EQ(read.seed, 7u);
  EXPECT_TRUE(read.complete);
  EXPECT_EQ(read.events, (std::map<std::string, int>{{"detection", 1}, {"kidnap", 1}}));
  ASSERT_EQ(read.localizers.size(), 2u);
  EXPECT_EQ(*read.localizers[0].figures.converged_at_s, 0.1);
  const std::vector<run_folder::MetricsCsvRow> rows = run_folder::read_metrics_csv((dir / "metrics.csv").string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].localizer, "b");
  EXPECT_EQ(rows[1].values.estimate.x, 1.1);
  EXPECT_EQ(rows[1].values.particles, 10u);
  const std::vector<run_folder::EventsCsvRow> events_read = run_folder::read_events_csv((dir / "events.csv").string());
  ASSERT_EQ(events_read.size(), 2u);
  EXPECT_EQ(events_read[0].event.detail, "to (3, 4)");
  EXPECT_EQ(events_read[1].event.source, "cam1");
  EXPECT_EQ(run_folder::read_timing_json((dir / "timing.json").string()).wall_seconds, 0.5);
}

TEST(Recorder, AStoppedRunIsMarkedIncompleteWithEveryRow) {
  const fs::path dir = testing_util::scratch_dir("recorder_test") / "stopped";
  fs::remove_all(dir);
  scenarios::RunRecorder rec(dir.string(), {"demo", "demo.yaml", 7, "test source", {"a"}, 0.0, {}, {}, false});
  scenarios::MetricsRow r;
  for (int i = 0; i < 3; ++i) {
    r.t = 0.1 * i;
    rec.add_row(0, r);
  }
  rec.finish(0.2, 0.5, {}, {}, /*complete=*/false);
  const std::string metrics = slurp(dir / "metrics.csv");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 4);  // the header and the three rows
  EXPECT_NE(slurp(dir / "summary.json").find("\"complete\": false"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "metrics.csv.partial"));
}

TEST(Recorder, TumLineIsAUnitQuaternionAboutZ) {
  EXPECT_EQ(run_folder::tum_line(1.5, {1, 2, M_PI / 2}), "1.500000 1.000000 2.000000 0 0 0 0.707106781 0.707106781\n");
}

TEST(Recorder, JsonEscape) { EXPECT_EQ(run_folder::json_escape("a\"b\\c\n"), "a\\\"b\\\\c\\n"); }
