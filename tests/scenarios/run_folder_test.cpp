// The run folder's schema (scenarios/run_folder): each file written then
// read back, small files written by hand read to known values, and bad
// files refused with the file, the line and the column or key.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "input_error_of.h"
#include "run_folder/events_csv.h"
#include "run_folder/files.h"
#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "run_folder/text.h"
#include "run_folder/timing_json.h"
#include "run_folder/trajectory_tum.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
namespace rf = run_folder;
using testing_util::input_error_of;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RunFolderFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing_util::scratch_dir("run_folder_test"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

const char* kMetricsHeader =
    "t,localizer,true_x,true_y,true_theta,est_x,est_y,est_theta,error_m,error_theta_deg,sample_error_m,particles,neff,"
    "position_sd_m,beams_within_10cm,robot\n";

}  // namespace

// ---- metrics.csv

TEST(MetricsCsv, HeaderIsTheColumnNamesInOrder) {
  EXPECT_EQ(rf::metrics_csv_header(), kMetricsHeader);
  EXPECT_STREQ(rf::metrics_column_name(rf::MetricsColumn::sample_error_m), "sample_error_m");
  EXPECT_STREQ(rf::metrics_column_name(rf::MetricsColumn::beams_within_10cm), "beams_within_10cm");
}

TEST(MetricsCsv, RowDigitsPerColumn) {
  rf::MetricsRow r;
  r.t = 0.1;
  r.truth = {1, 2, 0.5};
  r.estimate = {1.1, 2, -0.25};
  r.error_m = 0.1;
  r.error_theta_deg = 42.97183;
  r.sample_error_m = NAN;  // written empty
  r.particles = 10;
  r.neff = 9.5;
  r.position_sd_m = 0.25;
  r.beams_within_10cm = 0.8125;
  std::string line;
  rf::append_metrics_csv_row(line, "a,b", r);
  EXPECT_EQ(line, "0.100000,\"a,b\",1.000000,2.000000,0.500000,1.100000,2.000000,-0.250000,0.100000,42.9718,,10,9.50,"
                  "0.250000,0.8125,robot\n");
  line.clear();
  rf::append_metrics_csv_row(line, "laser", r, "lead");
  EXPECT_EQ(line.substr(line.size() - 12), "0.8125,lead\n");
}

TEST_F(RunFolderFiles, MetricsWrittenThenRead) {
  const std::string file = path(rf::kMetricsCsv);
  rf::MetricsCsvWriter w(file);
  rf::MetricsRow a;
  a.t = 1.5;
  a.truth = {1.25, -2.5, 3.0};
  a.estimate = {1.3, -2.4, 2.9};
  a.error_m = 0.111803;
  a.error_theta_deg = 5.7296;
  a.sample_error_m = 0.2;
  a.particles = 2000;
  a.neff = 1234.56;
  a.position_sd_m = 0.05;
  a.beams_within_10cm = NAN;
  w.write("kld", a);
  // Each row is on disk once written (an interrupted run keeps it).
  std::string first_row;
  rf::append_metrics_csv_row(first_row, "kld", a);
  EXPECT_EQ(slurp(file), rf::metrics_csv_header() + first_row);
  rf::MetricsRow b = a;
  b.t = 1.6;
  b.particles = 7;
  w.write("with \"quotes\", and a comma", b, "r,2");
  w.close();

  const std::vector<rf::MetricsCsvRow> rows = rf::read_metrics_csv(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].localizer, "kld");
  const rf::MetricsRow& r = rows[0].values;
  EXPECT_DOUBLE_EQ(r.t, 1.5);
  EXPECT_DOUBLE_EQ(r.truth.x, 1.25);
  EXPECT_DOUBLE_EQ(r.truth.y, -2.5);
  EXPECT_DOUBLE_EQ(r.truth.theta, 3.0);
  EXPECT_DOUBLE_EQ(r.estimate.x, 1.3);
  EXPECT_DOUBLE_EQ(r.estimate.theta, 2.9);
  EXPECT_DOUBLE_EQ(r.error_m, 0.111803);
  EXPECT_DOUBLE_EQ(r.error_theta_deg, 5.7296);
  EXPECT_DOUBLE_EQ(r.sample_error_m, 0.2);
  EXPECT_EQ(r.particles, 2000u);
  EXPECT_DOUBLE_EQ(r.neff, 1234.56);
  EXPECT_DOUBLE_EQ(r.position_sd_m, 0.05);
  EXPECT_TRUE(std::isnan(r.beams_within_10cm));
  EXPECT_EQ(rows[1].localizer, "with \"quotes\", and a comma");
  EXPECT_EQ(rows[1].values.particles, 7u);
  EXPECT_EQ(rows[0].robot, "robot");
  EXPECT_EQ(rows[1].robot, "r,2");
  EXPECT_EQ(rf::rows_of(rows, "kld").size(), 1u);
  EXPECT_EQ(rf::rows_of(rows, "with \"quotes\", and a comma", "r,2").size(), 1u);
  EXPECT_TRUE(rf::rows_of(rows, "kld", "r,2").empty());

  // Rewritten from what was read: the same bytes.
  rf::MetricsCsvWriter again(path("again.csv"));
  for (const auto& row : rows) again.write(row.localizer, row.values, row.robot);
  again.close();
  EXPECT_EQ(slurp(path("again.csv")), slurp(file));
}

TEST_F(RunFolderFiles, MetricsWrittenByHand) {
  // Columns in another order and integers where the writer puts decimals: found by name.
  const std::string file =
      write("metrics.csv",
            "localizer,t,true_x,true_y,true_theta,est_x,est_y,est_theta,error_m,error_theta_deg,sample_error_m,"
            "particles,neff,position_sd_m,beams_within_10cm\n"
            "mcl,0.5,1,2,0,1.5,2,0,0.5,0,0.75,300,250.5,0.125,1\n"
            "\n"
            "mcl,1,1,2,0,1,2,0,0,0,0.25,200,199,0.0625,0.5\n");
  const std::vector<rf::MetricsCsvRow> rows = rf::read_metrics_csv(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].line, 4);  // the empty line is skipped, and counted
  EXPECT_EQ(rows[0].values.t, 0.5);
  EXPECT_EQ(rows[0].values.estimate.x, 1.5);
  EXPECT_EQ(rows[0].values.sample_error_m, 0.75);
  EXPECT_EQ(rows[0].values.particles, 300u);
  EXPECT_EQ(rows[0].values.neff, 250.5);
  EXPECT_EQ(rows[1].values.position_sd_m, 0.0625);
  EXPECT_EQ(rows[1].values.beams_within_10cm, 0.5);
  EXPECT_EQ(rows[1].robot, "robot");  // a file from before teams: the lone robot's
  // A few columns only: the others need not be in the file.
  const std::string few = write("few.csv", "t,error_m\n2,0.5\n");
  const auto read = rf::read_metrics_csv(few, {rf::MetricsColumn::t, rf::MetricsColumn::error_m});
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].values.t, 2.0);
  EXPECT_EQ(read[0].values.error_m, 0.5);
}

TEST_F(RunFolderFiles, BadMetricsNameFileLineAndColumn) {
  const std::string row = "0.1,mcl,1,2,0,1,2,0,0.5,0,0.7,300,250,0.1,0.5,robot\n";
  write("metrics.csv", kMetricsHeader + row + "0.2,mcl,1,2\n");
  std::string e = input_error_of([&] { rf::read_metrics_csv(path("metrics.csv")); });
  EXPECT_NE(e.find("metrics.csv:3: expected 16 fields, got 4"), std::string::npos) << e;

  write("metrics.csv", kMetricsHeader + row + "0.2,mcl,1,2,0,x,2,0,0.5,0,0.7,300,250,0.1,0.5,robot\n");
  e = input_error_of([&] { rf::read_metrics_csv(path("metrics.csv")); });
  EXPECT_NE(e.find("metrics.csv:3: 'est_x': expected a number, got 'x'"), std::string::npos) << e;

  write("metrics.csv", kMetricsHeader + std::string("0.1,mcl,1,2,0,1,2,0,0.5,0,0.7,30.5,250,0.1,0.5,robot\n"));
  e = input_error_of([&] { rf::read_metrics_csv(path("metrics.csv")); });
  EXPECT_NE(e.find("metrics.csv:2: 'particles': expected a whole number, got '30.5'"), std::string::npos) << e;

  write("metrics.csv", "t,localizer,true_x\n");
  e = input_error_of([&] { rf::read_metrics_csv(path("metrics.csv")); });
  EXPECT_NE(e.find("metrics.csv:1: 'true_y': expected this column in the header"), std::string::npos) << e;

  write("metrics.csv", kMetricsHeader + std::string("0.1,\"mcl,1,2,0,1,2,0,0.5,0,0.7,300,250,0.1,0.5,robot\n"));
  e = input_error_of([&] { rf::read_metrics_csv(path("metrics.csv")); });
  EXPECT_NE(e.find("metrics.csv:2: expected a closing quote"), std::string::npos) << e;

  write("metrics.csv", "");
  e = input_error_of([&] { rf::read_metrics_csv(path("metrics.csv")); });
  EXPECT_NE(e.find("metrics.csv:1: expected a header line"), std::string::npos) << e;

  e = input_error_of([&] { rf::read_metrics_csv(path("none.csv")); });
  EXPECT_NE(e.find("none.csv: cannot read the file"), std::string::npos) << e;
}

// ---- events.csv

TEST_F(RunFolderFiles, EventsWrittenThenRead) {
  const std::string file = path(rf::kEventsCsv);
  rf::EventsCsvWriter w(file);
  w.write({0.2, "kidnap", "robot", 3.0, 4.0, "to (3, 4)"});
  w.write({10.0, "camera_off", "west", NAN, NAN, ""});
  w.write({12.5, "calibrated", "east", NAN, NAN, "rms \"1.2 px\",\nfloor 3 cm"});
  w.close();
  EXPECT_EQ(slurp(file),
            "t,kind,source,x,y,detail\n"
            "0.200000,kidnap,robot,3.000000,4.000000,\"to (3, 4)\"\n"
            "10.000000,camera_off,west,,,\n"
            "12.500000,calibrated,east,,,\"rms \"\"1.2 px\"\",\nfloor 3 cm\"\n");
  const std::vector<rf::EventsCsvRow> rows = rf::read_events_csv(file);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].event.stamp, 0.2);
  EXPECT_EQ(rows[0].event.kind, "kidnap");
  EXPECT_EQ(rows[0].event.source, "robot");
  EXPECT_EQ(rows[0].event.x, 3.0);
  EXPECT_EQ(rows[0].event.y, 4.0);
  EXPECT_EQ(rows[0].event.detail, "to (3, 4)");
  EXPECT_TRUE(std::isnan(rows[1].event.x));
  EXPECT_EQ(rows[2].line, 4);
  EXPECT_EQ(rows[2].event.detail, "rms \"1.2 px\",\nfloor 3 cm");  // a newline inside quotes belongs to the field

  write("bad.csv", "t,kind,source,x,y,detail\n1.0,kidnap,robot,three,4,\n");
  const std::string e = input_error_of([&] { rf::read_events_csv(path("bad.csv")); });
  EXPECT_NE(e.find("bad.csv:2: 'x': expected a number, got 'three'"), std::string::npos) << e;
}

// ---- summary.json

namespace {

rf::Summary sample_summary() {
  rf::Summary s;
  s.scenario = "office \"kidnap\"";
  s.scenario_file = "scenarios/office_kidnap.yaml";
  s.seed = 18446744073709551615ull;  // the largest seed survives the reading
  s.source = "simulator: office";
  s.version = "0.1.0";
  s.sim_seconds = 60.0;
  s.complete = true;
  s.events = {{"kidnap", 1}, {"detection", 25}};
  s.extra_numbers = {{"log_corrupt_lines_skipped", 1.0}, {"log_scan_stamps_adjusted", NAN}};
  rf::SummaryLocalizer a;
  a.name = "laser";
  a.figures.converged_at_s = 4.5;
  a.figures.final_error_m = 0.034;
  a.figures.rmse_after_convergence_m = 0.05;
  a.figures.heading_rmse_after_convergence_deg = 0.9;
  a.figures.mean_particles = 1234.5;
  a.figures.recoveries = {{30.0, 41.25}, {45.0, std::nullopt}};
  a.figures.confident_from_s = 3.0;
  a.figures.detections_applied = 12;
  a.figures.negative_frames_applied = 3;
  a.figures.first_detection_s = 0.6;
  a.figures.detection_resets = 1;
  rf::SummaryLocalizer b;
  b.name = "beam";
  b.figures.final_error_m = 2.0;
  b.figures.mean_particles = 5000.0;
  b.figures.ms_per_update = 1.5;  // a wall-clock figure: timing.json's, not written here
  s.localizers = {a, b};
  return s;
}

}  // namespace

TEST(SummaryJson, TextOfASmallSummary) {
  rf::Summary s;
  s.scenario = "demo";
  s.scenario_file = "demo.yaml";
  s.seed = 7;
  s.source = "test source";
  s.version = "0.1.0";
  s.sim_seconds = 1.0;
  s.complete = true;
  s.events = {{"kidnap", 1}};
  rf::SummaryLocalizer a;
  a.name = "a";
  a.figures.converged_at_s = 0.1;
  a.figures.recoveries = {{0.2, 0.5}};
  s.localizers = {a};
  EXPECT_EQ(rf::summary_json(s),
            "{\n  \"scenario\": \"demo\",\n  \"scenario_file\": \"demo.yaml\",\n  \"seed\": 7,\n  \"source\": \"test "
            "source\",\n  \"version\": \"0.1.0\",\n  \"sim_seconds\": 1.000000,\n  \"complete\": true,\n  \"events\": "
            "{\"kidnap\": 1},\n  \"localizers\": {\n    \"a\": {\"converged_at_s\": 0.100000, \"final_error_m\": "
            "0.000000, \"rmse_after_convergence_m\": null, \"heading_rmse_after_convergence_deg\": null, "
            "\"mean_particles\": 0.000000, \"confident_from_s\": null, \"beams_within_10cm\": null, "
            "\"beams_within_10cm_whole_run\": null, \"detections_applied\": 0, \"negative_frames_applied\": 0, "
            "\"first_detection_s\": null, \"detection_resets\": 0, \"recoveries\": [{\"kidnap_at_s\": 0.200000, "
            "\"recovered_at_s\": 0.500000, \"recovery_time_s\": 0.300000}]}\n  }\n}\n");
}

TEST_F(RunFolderFiles, SummaryWrittenThenRead) {
  rf::Summary s = sample_summary();
  rf::RunProfile p;
  p.setup_s = 0.5;
  p.localizers = {{"laser", 0.1, 2.0}, {"beam", 0.2, 3.0}};
  p.total_s = 9.0;
  s.profile = p;
  const std::string file = path(rf::kSummaryJson);
  rf::write_summary_json(file, s);
  const rf::Summary r = rf::read_summary_json(file);
  EXPECT_EQ(r.scenario, s.scenario);
  EXPECT_EQ(r.scenario_file, s.scenario_file);
  EXPECT_EQ(r.seed, s.seed);
  EXPECT_EQ(r.source, s.source);
  EXPECT_EQ(r.version, s.version);
  EXPECT_EQ(r.sim_seconds, 60.0);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.events, s.events);
  ASSERT_EQ(r.extra_numbers.size(), 2u);
  EXPECT_EQ(r.extra_numbers.at("log_corrupt_lines_skipped"), 1.0);
  EXPECT_TRUE(std::isnan(r.extra_numbers.at("log_scan_stamps_adjusted")));  // written null
  ASSERT_EQ(r.localizers.size(), 2u);
  EXPECT_EQ(r.localizers[0].name, "laser");  // in file order, not by name
  const rf::LocalizerSummary& a = r.localizer("laser")->figures;
  EXPECT_EQ(*a.converged_at_s, 4.5);
  EXPECT_EQ(a.final_error_m, 0.034);
  EXPECT_EQ(*a.heading_rmse_after_convergence_deg, 0.9);
  ASSERT_EQ(a.recoveries.size(), 2u);
  EXPECT_EQ(a.recoveries[0].kidnap_at_s, 30.0);
  EXPECT_EQ(*a.recoveries[0].recovered_at_s, 41.25);
  EXPECT_FALSE(a.recoveries[1].recovered_at_s);
  EXPECT_EQ(r.localizer("laser")->recovery_times_s, (std::vector<std::optional<double>>{11.25, std::nullopt}));
  EXPECT_EQ(a.detections_applied, 12u);
  EXPECT_EQ(a.negative_frames_applied, 3u);
  EXPECT_EQ(*a.first_detection_s, 0.6);
  EXPECT_EQ(a.detection_resets, 1u);
  EXPECT_FALSE(r.localizer("beam")->figures.converged_at_s);
  EXPECT_FALSE(r.localizer("beam")->figures.ms_per_update);
  EXPECT_EQ(r.localizer("walker"), nullptr);
  ASSERT_TRUE(r.profile);
  EXPECT_EQ(r.profile->localizers[1].name, "beam");
  EXPECT_EQ(r.profile->localizers[1].update_s, 3.0);
  EXPECT_EQ(r.profile->total_s, 9.0);
  // What was read writes the same bytes.
  EXPECT_EQ(rf::summary_json(r), slurp(file));
  EXPECT_TRUE(rf::summary_complete(file));
  s.complete = false;
  rf::write_summary_json(file, s);
  EXPECT_FALSE(rf::summary_complete(file));
}

TEST_F(RunFolderFiles, BadSummaryNamesFileLineAndKey) {
  const auto error_of = [&](const std::string& text) {
    write("summary.json", text);
    return input_error_of([&] { rf::read_summary_json(path("summary.json")); });
  };
  const std::string head = "{\n  \"scenario\": \"o\",\n  \"seed\": 1,\n  \"complete\": true,\n";
  std::string e = error_of(head + "  \"localizers\": {\n    \"kld\": {\"converged_at_s\": \"soon\"}\n  }\n}\n");
  EXPECT_NE(e.find("summary.json:6: 'localizers.kld.converged_at_s': expected a number or null"), std::string::npos) << e;
  e = error_of(head + "  \"localizers\": {\"kld\": {\"recoveries\": [{\"kidnap_at_s\": true}]}}\n}\n");
  EXPECT_NE(e.find("summary.json:5: 'localizers.kld.recoveries[0].kidnap_at_s': expected a number or null"),
            std::string::npos)
      << e;
  e = error_of(head + "  \"localizers\": {\"kld\": {\"detections_applied\": 2.5}}\n}\n");
  EXPECT_NE(e.find("'localizers.kld.detections_applied': expected a whole number"), std::string::npos) << e;
  e = error_of(head + "  \"localizers\": {},\n  \"note\": \"hello\"\n}\n");
  EXPECT_NE(e.find("summary.json:6: 'note': expected a number"), std::string::npos) << e;
  e = error_of("{\"scenario\": \"o\", \"seed\": -1, \"complete\": true, \"localizers\": {}}");
  EXPECT_NE(e.find("summary.json:1: 'seed': expected a whole number"), std::string::npos) << e;
  e = error_of("{\"scenario\": \"o\", \"complete\": true, \"localizers\": {}}");
  EXPECT_NE(e.find("'seed': expected this key"), std::string::npos) << e;
  e = error_of(head + "  \"localizers\": {\n    \"kld\": {\"converged_at_s\": 1.0,}\n  }\n}\n");
  EXPECT_NE(e.find("summary.json:6: not valid JSON: expected a key in quotes"), std::string::npos) << e;
  e = error_of(head + "  \"localizers\": {}\n");
  EXPECT_NE(e.find("summary.json:6: not valid JSON: expected ',' or '}'"), std::string::npos) << e;
  e = error_of("[1, 2]");
  EXPECT_NE(e.find("summary.json:1: expected an object"), std::string::npos) << e;
  e = error_of(std::string(100, '[') + std::string(100, ']'));
  EXPECT_NE(e.find("nested too deeply"), std::string::npos) << e;
  EXPECT_NE(input_error_of([&] { rf::read_summary_json(path("none.json")); }).find("none.json: cannot read the file"),
            std::string::npos);
  EXPECT_FALSE(rf::summary_complete(path("none.json")));
  write("summary.json", "{\"complete\": \"true\"}");
  EXPECT_FALSE(rf::summary_complete(path("summary.json")));  // a string is not true
}

// ---- timing.json

TEST_F(RunFolderFiles, TimingWrittenThenRead) {
  rf::Timing t;
  t.wall_seconds = 0.5;
  t.localizers = {{"a", 0.25, std::nullopt}};
  EXPECT_EQ(rf::timing_json(t),
            "{\n  \"wall_seconds\": 0.500000,\n  \"localizers\": {\n    \"a\": {\"ms_per_update\": 0.250000, "
            "\"ns_per_particle_beam\": null}\n  }\n}\n");
  t.realtime_factor = 369.0;
  rf::RunProfile p;
  p.setup_s = 1.25;
  p.simulation_s = 2.0;
  p.localizers = {{"a", 0.125, 4.0}};
  p.total_s = 8.0;
  t.profile = p;
  const std::string file = path(rf::kTimingJson);
  rf::write_timing_json(file, t);
  const std::string text = slurp(file);
  EXPECT_NE(text.find("\"realtime_factor\": 369.000000,\n  \"setup_seconds\": 1.250000"), std::string::npos) << text;
  EXPECT_NE(text.find("\"a\": {\"ms_per_update\": 0.250000, \"ns_per_particle_beam\": null, \"setup_seconds\": 0.125000}"),
            std::string::npos)
      << text;
  const rf::Timing r = rf::read_timing_json(file);
  EXPECT_EQ(r.wall_seconds, 0.5);
  EXPECT_EQ(*r.realtime_factor, 369.0);
  ASSERT_EQ(r.localizers.size(), 1u);
  EXPECT_EQ(*r.localizers[0].ms_per_update, 0.25);
  EXPECT_FALSE(r.localizers[0].ns_per_particle_beam);
  ASSERT_TRUE(r.profile);
  EXPECT_EQ(r.profile->setup_s, 1.25);
  EXPECT_EQ(r.profile->localizers[0].setup_s, 0.125);
  EXPECT_EQ(rf::timing_json(r), text);

  write("bad.json", "{\n  \"wall_seconds\": 1,\n  \"localizers\": {\"a\": {\"ms_per_update\": [1]}}\n}\n");
  const std::string e = input_error_of([&] { rf::read_timing_json(path("bad.json")); });
  EXPECT_NE(e.find("bad.json:3: 'localizers.a.ms_per_update': expected a number or null"), std::string::npos) << e;
}

// ---- text

TEST(RunFolderText, EscapesAndFields) {
  EXPECT_EQ(rf::json_escape("a\"b\\c\n\t\x01"), "a\\\"b\\\\c\\n\\t\\u0001");
  EXPECT_EQ(rf::json_number(0.1), "0.100000");
  EXPECT_EQ(rf::json_number(std::nullopt), "null");
  EXPECT_EQ(rf::json_number(INFINITY), "null");
  EXPECT_EQ(rf::csv_field("plain"), "plain");
  EXPECT_EQ(rf::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(rf::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(rf::trajectory_file("kld"), "trajectory_kld.tum");
  EXPECT_EQ(rf::tum_line(1.5, {1, 2, M_PI / 2}), "1.500000 1.000000 2.000000 0 0 0 0.707106781 0.707106781\n");
}

TEST_F(RunFolderFiles, JsonStringsReadBack) {
  // Escapes the writer makes, and those another writer may (\u with a surrogate pair, \/).
  write("summary.json",
        "{\"scenario\": \"a\\\"b\\\\c\\n\\u00e9\\ud83d\\ude00\\/\", \"seed\": 0, \"complete\": false, \"localizers\": {}}");
  EXPECT_EQ(rf::read_summary_json(path("summary.json")).scenario, "a\"b\\c\n\xc3\xa9\xf0\x9f\x98\x80/");
}
