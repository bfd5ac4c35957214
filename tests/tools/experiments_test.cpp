// The experiments library below dsmcl sweep and dsmcl plot: intervals
// against their closed forms, curves and tables from runs worked out by
// hand, run folders read back (and refused), worker processes, the figure.

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/aggregate.h"
#include "experiments/figure.h"
#include "experiments/run_folder.h"
#include "experiments/statistics.h"
#include "experiments/sweep_plan.h"
#include "experiments/workers.h"
#include "input_error_of.h"
#include "scratch_dir.h"

namespace ex = experiments;
namespace fs = std::filesystem;

namespace {

using testing_util::input_error_of;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---- statistics

TEST(Statistics, StudentTQuantilesMatchTables) {
  // Two-sided 95% critical values (any statistics table).
  EXPECT_NEAR(ex::t_quantile(0.975, 1), 12.706204736, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.975, 4), 2.776445105, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.975, 9), 2.262157163, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.975, 19), 2.093024054, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.975, 100), 1.983971519, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.975, 1e7), 1.959963985, 1e-6);  // the normal's
  EXPECT_NEAR(ex::t_quantile(0.995, 9), 3.249835541, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.025, 9), -2.262157163, 1e-8);
  EXPECT_NEAR(ex::t_quantile(0.5, 3), 0.0, 1e-10);
}

TEST(Statistics, MeanWithTInterval) {
  const ex::Estimate e = ex::mean_t_interval({1, 2, 3, 4, 5});
  EXPECT_EQ(e.n, 5u);
  EXPECT_DOUBLE_EQ(e.mean, 3.0);
  // s = sqrt(2.5), half width t(0.975, 4) s / sqrt(5).
  const double half = 2.776445105 * std::sqrt(2.5) / std::sqrt(5.0);
  ASSERT_TRUE(e.low && e.high);
  EXPECT_NEAR(*e.low, 3.0 - half, 1e-8);
  EXPECT_NEAR(*e.high, 3.0 + half, 1e-8);
  // NaN left out; one value: a mean, no interval; none: NaN.
  const ex::Estimate one = ex::mean_t_interval({NAN, 4.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_DOUBLE_EQ(one.mean, 4.0);
  EXPECT_FALSE(one.low);
  EXPECT_TRUE(std::isnan(ex::mean_t_interval({}).mean));
}

TEST(Statistics, AFloorCutsTheIntervalNotTheMean) {
  // symmetric_corridor's camera localizer: nine seeds at 0 s, one late.
  const std::vector<double> times = {0, 0, 0, 0, 0, 0, 0, 0, 0, 3.1};
  const ex::Estimate free = ex::mean_t_interval(times);
  ASSERT_TRUE(free.low && free.high);
  EXPECT_LT(*free.low, 0.0);
  const ex::Estimate cut = ex::mean_t_interval(times, 0.0);
  EXPECT_DOUBLE_EQ(cut.mean, free.mean);
  EXPECT_DOUBLE_EQ(*cut.low, 0.0);
  EXPECT_DOUBLE_EQ(*cut.high, *free.high);
  // A floor below the interval changes nothing.
  EXPECT_DOUBLE_EQ(*ex::mean_t_interval({10, 11, 12}, 0.0).low, *ex::mean_t_interval({10, 11, 12}).low);
}

TEST(Statistics, WilsonScoreInterval) {
  const ex::Share half = ex::wilson_interval(5, 10);
  EXPECT_DOUBLE_EQ(half.share, 0.5);
  EXPECT_NEAR(half.low, 0.236593, 1e-6);
  EXPECT_NEAR(half.high, 0.763407, 1e-6);
  const ex::Share none = ex::wilson_interval(0, 10);
  EXPECT_NEAR(none.low, 0.0, 1e-12);
  EXPECT_NEAR(none.high, 0.277533, 1e-6);
  const ex::Share all = ex::wilson_interval(10, 10);
  EXPECT_NEAR(all.low, 0.722467, 1e-6);
  EXPECT_NEAR(all.high, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(ex::wilson_interval(0, 0).share));
}

// ---- curves and tables

ex::RunData run(const std::string& scenario, std::uint64_t seed, const std::vector<double>& t,
                const std::map<std::string, std::vector<double>>& errors,
                const std::map<std::string, std::optional<double>>& converged = {}) {
  ex::RunData r;
  r.scenario = scenario;
  r.seed = seed;
  r.complete = true;
  for (const auto& [name, e] : errors) {
    r.localizers.push_back(name);
    ex::Series& s = r.series[name];
    s.t = t;
    s.error_m = e;
    s.sample_error_m = std::vector<double>(e.size(), 10.0);
    s.particles = std::vector<double>(e.size(), 1000.0);
    ex::LocalizerFigures f;
    const auto c = converged.find(name);
    if (c != converged.end() && c->second) {
      f.converged_at_s = *c->second;
      f.rmse_after_convergence_m = *c->second / 100.0;
    }
    r.figures[name] = f;
  }
  return r;
}

TEST(Aggregate, MeanAndTBandPerGridTime) {
  const std::vector<ex::RunData> runs = {run("office", 1, {0.0, 0.1, 0.2}, {{"mcl", {1, 2, 3}}}),
                                         run("office", 2, {0.0, 0.1, 0.2}, {{"mcl", {3, 4, 5}}}),
                                         run("office", 3, {0.0, 0.1}, {{"mcl", {5, 6}}})};
  const ex::Aggregate a = ex::aggregate(runs, {{}, {}, {}}, ex::Metric::error);
  ASSERT_EQ(a.curves.size(), 1u);
  const ex::Curve& c = a.curves[0];
  ASSERT_EQ(c.t.size(), 3u);
  EXPECT_NEAR(c.t[2], 0.2, 1e-12);
  EXPECT_EQ(c.runs, 3u);
  EXPECT_EQ(c.n, (std::vector<std::size_t>{3, 3, 2}));
  EXPECT_DOUBLE_EQ(c.mean[0], 3.0);  // (1 + 3 + 5) / 3
  EXPECT_DOUBLE_EQ(c.mean[2], 4.0);  // (3 + 5) / 2: the third run ended
  // t(0.975, 2) s / sqrt(3) with s = 2; t(0.975, 1) s / sqrt(2) with s = sqrt(2).
  EXPECT_NEAR(c.high[0] - c.mean[0], 4.302652730 * 2.0 / std::sqrt(3.0), 1e-7);
  EXPECT_NEAR(c.mean[2] - c.low[2], 12.706204736, 1e-7);
  EXPECT_EQ(c.label, "mcl");
  const ex::Aggregate p = ex::aggregate(runs, {{}, {}, {}}, ex::Metric::particles);
  EXPECT_DOUBLE_EQ(p.curves[0].mean[1], 1000.0);
}

TEST(Aggregate, OffGridStampsHoldTheLastScan) {
  // Scans at 0.05 and 0.15 (step 0.1): the grid time 0.1 takes the 0.05 scan's value.
  const std::vector<ex::RunData> runs = {run("o", 1, {0.05, 0.15, 0.25}, {{"mcl", {7, 8, 9}}})};
  const ex::Curve c = ex::aggregate(runs, {{}}, ex::Metric::error).curves[0];
  ASSERT_EQ(c.t.size(), 2u);  // 0.0 is before the first scan
  EXPECT_NEAR(c.t[0], 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(c.mean[0], 7.0);
  EXPECT_DOUBLE_EQ(c.mean[1], 8.0);
  EXPECT_TRUE(std::isnan(c.low[0]));  // one run: no band
}

TEST(Aggregate, GroupsByConditionAndLocalizerInOrder) {
  const std::vector<std::pair<std::string, std::string>> v3 = {{"localizers.0.max_particles", "3000"}},
                                                         v6 = {{"localizers.0.max_particles", "6000"}};
  const ex::RunRef r3{"", "localizers.0.max_particles=3000", v3}, r6{"", "localizers.0.max_particles=6000", v6};
  const std::vector<double> t = {0.0, 1.0};
  const std::vector<ex::RunData> runs = {
      run("office", 1, t, {{"kld", {1, 1}}, {"fixed", {2, 2}}}, {{"kld", 2.0}, {"fixed", 1.0}}),
      run("office", 2, t, {{"kld", {1, 1}}, {"fixed", {2, 2}}}, {{"kld", 4.0}, {"fixed", std::nullopt}}),
      run("office", 3, t, {{"kld", {1, 1}}, {"fixed", {2, 2}}}, {{"kld", std::nullopt}, {"fixed", std::nullopt}}),
      run("office", 1, t, {{"kld", {3, 3}}, {"fixed", {4, 4}}}, {{"kld", 1.0}, {"fixed", 1.0}}),
  };
  const ex::Aggregate a = ex::aggregate(runs, {r3, r3, r3, r6}, ex::Metric::error);
  ASSERT_EQ(a.curves.size(), 4u);
  // summary.json lists localizers in key order (fixed before kld) in this fake; groups follow it.
  EXPECT_EQ(a.curves[0].label, "fixed, max_particles = 3000");
  EXPECT_EQ(a.curves[1].label, "kld, max_particles = 3000");
  EXPECT_EQ(a.curves[3].label, "kld, max_particles = 6000");
  EXPECT_EQ(a.varied_keys, (std::vector<std::string>{"localizers.0.max_particles"}));
  const ex::TableRow& kld3 = a.table[1];
  EXPECT_EQ(kld3.runs, 3u);
  EXPECT_EQ(kld3.converged.k, 2u);
  EXPECT_NEAR(kld3.converged.share, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(kld3.convergence_time_s.mean, 3.0);  // seeds 1 and 2: 2 s and 4 s
  EXPECT_NEAR(*kld3.convergence_time_s.high - 3.0, 12.706204736, 1e-7);  // t(0.975, 1) sqrt(2) / sqrt(2)
  EXPECT_DOUBLE_EQ(kld3.error_after_convergence_m.mean, 0.03);
  EXPECT_EQ(a.table[0].converged.k, 1u);
  EXPECT_FALSE(a.table[0].convergence_time_s.low);  // one converged seed: no interval

  const std::string csv = ex::table_csv(a);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "scenario,localizer,condition,localizers.0.max_particles,runs,converged,converged_share,"
            "converged_share_low,converged_share_high,convergence_time_s,convergence_time_low_s,"
            "convergence_time_high_s,error_after_convergence_m,error_after_convergence_low_m,"
            "error_after_convergence_high_m,kidnaps,recovered,recovered_share,recovery_time_s,recovery_time_low_s,"
            "recovery_time_high_s");
  EXPECT_NE(csv.find("\noffice,kld,localizers.0.max_particles=3000,3000,3,2,0.6667,0.2077,0.9385,3.000,0.000,15.706,"
                     "0.0300,0.0000,0.1571,"),  // intervals cut at 0 (mean_t_interval floor)
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\noffice,fixed,localizers.0.max_particles=3000,3000,3,1,0.3333,0.0615,0.7923,1.000,,,0.0100,,,0,0,,,,\n"),
            std::string::npos)
      << csv;
  const std::string md = ex::table_markdown(a);
  EXPECT_NE(md.find("| kld | localizers.0.max_particles=3000 | 3 | 2/3 = 67% [21, 94] | 3.00 [0.00, 15.71] | 0.030 [0.000, 0.157] |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Wilson's score interval"), std::string::npos);
  EXPECT_EQ(md.find("kidnaps recovered"), std::string::npos);  // no kidnap: no such columns
}

// A kidnapping scenario's table: the share of kidnaps recovered from and the
// mean recovery time over those (summary.json's recoveries).
TEST(Aggregate, RecoveriesFromKidnaps) {
  const std::vector<double> t = {0.0, 1.0};
  std::vector<ex::RunData> runs = {run("kidnap", 1, t, {{"laser", {1, 1}}}, {{"laser", 0.0}}),
                                   run("kidnap", 2, t, {{"laser", {1, 1}}}, {{"laser", 0.0}}),
                                   run("kidnap", 3, t, {{"laser", {1, 1}}}, {{"laser", 0.0}})};
  runs[0].figures["laser"].recovery_times_s = {10.0};
  runs[1].figures["laser"].recovery_times_s = {14.0};
  runs[2].figures["laser"].recovery_times_s = {std::nullopt};
  const ex::RunRef ref{"", "", {}};
  const ex::Aggregate a = ex::aggregate(runs, {ref, ref, ref}, ex::Metric::error);
  ASSERT_EQ(a.table.size(), 1u);
  EXPECT_EQ(a.table[0].recovered.k, 2u);
  EXPECT_EQ(a.table[0].recovered.n, 3u);
  EXPECT_DOUBLE_EQ(a.table[0].recovery_time_s.mean, 12.0);
  const std::string md = ex::table_markdown(a);
  EXPECT_NE(md.find("| kidnaps recovered | recovery time (s) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2/3 = 67% [21, 94] | 12.00 ["), std::string::npos) << md;
  EXPECT_NE(ex::table_csv(a).find(",3,2,0.6667,12.000,"), std::string::npos) << ex::table_csv(a);
}

// plot --by: runs that differ only in a key not grouped by (a start pose)
// fall into one group; the kept keys keep the order given.
TEST(Aggregate, GroupByKeysMergesTheOtherVariedKeys) {
  auto ref = [](const std::string& layout, const std::string& start) {
    return ex::RunRef{"", "camera_layout=" + layout + ",robot.start=" + start,
                      {{"camera_layout", layout}, {"robot.start", start}}};
  };
  std::vector<ex::RunRef> refs = {ref("0", "[1,5,0]"), ref("0", "[9,5,0]"), ref("8", "[1,5,0]"), ref("8", "[9,5,0]")};
  ex::group_by_keys(refs, {"camera_layout"});
  EXPECT_EQ(refs[0].condition, "camera_layout=0");
  EXPECT_EQ(refs[1].condition, "camera_layout=0");
  EXPECT_EQ(refs[3].condition, "camera_layout=8");
  EXPECT_EQ(refs[3].values, (std::vector<std::pair<std::string, std::string>>{{"camera_layout", "8"}}));
  const std::vector<double> t = {0.0, 1.0};
  const std::vector<ex::RunData> runs = {
      run("study", 1, t, {{"laser", {2, 2}}}, {{"laser", 9.0}}), run("study", 1, t, {{"laser", {4, 4}}}, {{"laser", 7.0}}),
      run("study", 1, t, {{"laser", {1, 1}}}, {{"laser", 2.0}}), run("study", 1, t, {{"laser", {1, 1}}}, {{"laser", 4.0}})};
  const ex::Aggregate a = ex::aggregate(runs, refs, ex::Metric::error);
  ASSERT_EQ(a.table.size(), 2u);
  EXPECT_EQ(a.table[0].runs, 2u);
  EXPECT_DOUBLE_EQ(a.table[0].convergence_time_s.mean, 8.0);
  EXPECT_DOUBLE_EQ(a.table[1].convergence_time_s.mean, 3.0);
  EXPECT_EQ(a.curves[0].label, "laser, camera_layout = 0");
  // A file's value is shown by its name, not its folders.
  std::vector<ex::RunRef> files = {{"", "camera_calibration=../runs/cal_truth.yaml",
                                    {{"camera_calibration", "../runs/cal_truth.yaml"}}}};
  const ex::Aggregate by_file = ex::aggregate({runs[0]}, files, ex::Metric::error);
  EXPECT_EQ(by_file.curves[0].label, "laser, camera_calibration = cal_truth.yaml");
  ASSERT_EQ(a.curves[0].mean.size(), 2u);
  EXPECT_DOUBLE_EQ(a.curves[0].mean[1], 3.0);  // errors 2 and 4 at t = 1

  std::vector<ex::RunRef> again = {ref("0", "[1,5,0]")};
  const std::string e = input_error_of([&] { ex::group_by_keys(again, {"camera_layot"}); });
  EXPECT_NE(e.find("--by"), std::string::npos) << e;
  EXPECT_NE(e.find("camera_layot"), std::string::npos) << e;
  EXPECT_NE(e.find("(camera_layout, robot.start)"), std::string::npos) << e;
}

// plot --localizers: the others are dropped from every run.
TEST(Aggregate, KeepLocalizersDropsTheOthers) {
  const std::vector<double> t = {0.0, 1.0};
  std::vector<ex::RunData> runs = {run("study", 1, t, {{"laser", {2, 2}}, {"laser+cameras", {1, 1}}}),
                                   run("study", 2, t, {{"laser", {2, 2}}, {"laser+cameras", {1, 1}}})};
  ex::keep_localizers(runs, {"laser+cameras"});
  for (const ex::RunData& r : runs) {
    EXPECT_EQ(r.localizers, (std::vector<std::string>{"laser+cameras"}));
    EXPECT_EQ(r.series.count("laser"), 0u);
    EXPECT_EQ(r.figures.count("laser"), 0u);
  }
  const ex::RunRef ref{"", "", {}};
  EXPECT_EQ(ex::aggregate(runs, {ref, ref}, ex::Metric::error).curves.size(), 1u);
  const std::string e = input_error_of([&] { ex::keep_localizers(runs, {"lazer"}); });
  EXPECT_NE(e.find("--localizers"), std::string::npos) << e;
  EXPECT_NE(e.find("(laser+cameras)"), std::string::npos) << e;
}

TEST(Aggregate, SeveralScenariosAreNamedInTheLegend) {
  const std::vector<ex::RunData> runs = {run("a", 1, {0.0}, {{"mcl", {1}}}), run("b", 1, {0.0}, {{"mcl", {2}}})};
  const ex::Aggregate a = ex::aggregate(runs, {{}, {}}, ex::Metric::error);
  ASSERT_EQ(a.curves.size(), 2u);
  EXPECT_EQ(a.curves[1].label, "b: mcl");
  EXPECT_NE(ex::table_markdown(a).find("| b | mcl |"), std::string::npos);
}

TEST(Aggregate, Metrics) {
  EXPECT_EQ(ex::parse_metric("sample_error"), ex::Metric::sample_error);
  EXPECT_EQ(ex::metric_column(ex::Metric::particles), "particles");
  EXPECT_NE(ex::axis_label(ex::Metric::error).find("(m)"), std::string::npos);
  EXPECT_EQ(input_error_of([] { ex::parse_metric("speed"); }).rfind("--metric: ", 0), 0u);
}

// ---- run folders on disk

class RunFolders : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing_util::scratch_dir("experiments_test"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write_run(const std::string& name, bool complete, const std::string& metrics_rows) {
    const fs::path d = dir_ / name;
    fs::create_directories(d);
    std::ofstream(d / "summary.json")
        << "{\n  \"scenario\": \"office\",\n  \"seed\": 4,\n  \"complete\": " << (complete ? "true" : "false")
        << ",\n  \"localizers\": {\n    \"kld\": {\"converged_at_s\": 2.5, \"final_error_m\": 0.1, "
           "\"rmse_after_convergence_m\": 0.04, \"mean_particles\": 900.0},\n    \"beam\": {\"converged_at_s\": null, "
           "\"final_error_m\": 3.0, \"rmse_after_convergence_m\": null, \"mean_particles\": 5000.0}\n  }\n}\n";
    std::ofstream(d / "metrics.csv")
        << "t,localizer,true_x,true_y,true_theta,est_x,est_y,est_theta,error_m,error_theta_deg,sample_error_m,"
           "particles,neff,position_sd_m,beams_within_10cm\n"
        << metrics_rows;
    return d;
  }
  fs::path dir_;
};

const char* kRows =
    "0.000000,kld,1,2,0,1,2,0,0.500000,1,0.700000,1000,9,0.1,0.5\n"
    "0.000000,beam,1,2,0,1,2,0,4.000000,1,5.000000,5000,9,0.1,0.5\n"
    "0.100000,kld,1,2,0,1,2,0,0.250000,1,,800,9,0.1,0.5\n";

TEST_F(RunFolders, ReadsSummaryAndMetrics) {
  const fs::path d = write_run("r", true, kRows);
  EXPECT_TRUE(ex::run_complete(d.string()));
  const ex::RunData r = ex::read_run_folder(d.string());
  EXPECT_EQ(r.scenario, "office");
  EXPECT_EQ(r.seed, 4u);
  EXPECT_EQ(r.localizers, (std::vector<std::string>{"kld", "beam"}));
  EXPECT_DOUBLE_EQ(*r.figures.at("kld").converged_at_s, 2.5);
  EXPECT_FALSE(r.figures.at("beam").converged_at_s);
  const ex::Series& kld = r.series.at("kld");
  EXPECT_EQ(kld.t, (std::vector<double>{0.0, 0.1}));
  EXPECT_EQ(kld.error_m, (std::vector<double>{0.5, 0.25}));
  EXPECT_TRUE(std::isnan(kld.sample_error_m[1]));  // the recorder writes non-finite as empty
  EXPECT_EQ(r.series.at("beam").particles, (std::vector<double>{5000.0}));
}

TEST_F(RunFolders, BadFilesNameFileLineAndColumn) {
  const fs::path d = write_run("bad", true, "0.0,kld,1,2,0,1,2,0,zero,1,0.7,1000,9,0.1,0.5\n");
  EXPECT_NE(input_error_of([&] { ex::read_run_folder(d.string()); }).find("metrics.csv:2: 'error_m': expected a number"),
            std::string::npos);
  write_run("bad", true, "0.0,kld,1,2\n");
  EXPECT_NE(input_error_of([&] { ex::read_run_folder(d.string()); }).find("metrics.csv:2: expected 15 fields, got 4"),
            std::string::npos);
  write_run("bad", true, "0.0,walker,1,2,0,1,2,0,0.5,1,0.7,1000,9,0.1,0.5\n");
  EXPECT_NE(input_error_of([&] { ex::read_run_folder(d.string()); }).find("'walker' is not a localizer"), std::string::npos);
  std::ofstream(d / "metrics.csv") << "t,localizer\n";
  EXPECT_NE(input_error_of([&] { ex::read_run_folder(d.string()); }).find("metrics.csv:1: 'error_m'"), std::string::npos);
  std::ofstream(d / "summary.json") << "{\"scenario\": \"o\", \"seed\": 1, \"complete\": true, \"localizers\": "
                                       "{\"kld\": {\"converged_at_s\": \"soon\"}}}";
  EXPECT_NE(input_error_of([&] { ex::read_run_folder(d.string()); }).find("'localizers.kld.converged_at_s'"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { ex::read_run_folder((dir_ / "none").string()); }).find("cannot read"), std::string::npos);
  EXPECT_FALSE(ex::run_complete((dir_ / "none").string()));
}

TEST_F(RunFolders, CollectsSweepsAndPlainRunFolders) {
  const ex::SweepPlan plan = ex::make_plan("s.yaml", "office", {}, "", {ex::parse_vary("duration=5,6")}, {1, 2});
  const fs::path sweep = dir_ / "sweep";
  fs::create_directories(sweep);
  std::ofstream(sweep / "sweep.json") << ex::sweep_json(plan);
  write_run("sweep/duration=5/seed1", true, kRows);
  write_run("sweep/duration=5/seed2", true, kRows);
  write_run("sweep/duration=6/seed1", false, kRows);  // still running; seed2 not started
  const fs::path plain = write_run("plain", true, kRows);
  const ex::Collected c = ex::collect_runs({sweep.string(), plain.string()});
  ASSERT_EQ(c.runs.size(), 3u);
  EXPECT_EQ(c.runs[0].condition, "duration=5");
  EXPECT_EQ(c.runs[0].values, (std::vector<std::pair<std::string, std::string>>{{"duration", "5"}}));
  EXPECT_EQ(c.runs[2].folder, plain.string());
  EXPECT_EQ(c.runs[2].condition, "");
  EXPECT_EQ(c.missing.size(), 2u);
  EXPECT_NE(input_error_of([&] { ex::collect_runs({(dir_ / "sweep/duration=6").string()}); })
                .find("expected a sweep folder (with sweep.json) or a run folder"),
            std::string::npos);
}

// ---- worker processes

class Workers : public RunFolders {};

ex::Job sh(const std::string& script, const fs::path& log) { return {{"/bin/sh", "-c", script}, log.string()}; }

TEST_F(Workers, ExitCodesLogsAndOrder) {
  std::vector<std::size_t> done;
  ex::PoolOptions o;
  o.workers = 2;
  o.on_done = [&](std::size_t j, const ex::JobResult&) { done.push_back(j); };
  const auto r = ex::run_jobs({sh("echo out; echo err >&2; exit 0", dir_ / "a.log"), sh("exit 3", dir_ / "b.log"),
                               sh("kill -9 $$", dir_ / "c.log"), {{"/nonexistent/program"}, (dir_ / "d.log").string()}},
                              o);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].exit_code, 0);
  EXPECT_EQ(r[1].exit_code, 3);
  EXPECT_EQ(r[2].exit_code, 128 + 9);
  EXPECT_EQ(r[3].exit_code, 127);
  EXPECT_EQ(slurp(dir_ / "a.log"), "out\nerr\n");
  EXPECT_EQ(done.size(), 4u);
}

TEST_F(Workers, TwoWorkersRunAtOnceOneRunsInTurn) {
  // Each job waits (at most 10 s) for the other's flag: only concurrent jobs both succeed.
  const std::string a = (dir_ / "a").string(), b = (dir_ / "b").string();
  const auto wait_for = [](const std::string& mine, const std::string& other) {
    return "touch " + mine + "; for i in $(seq 200); do [ -e " + other + " ] && exit 0; sleep 0.05; done; exit 1";
  };
  ex::PoolOptions two;
  two.workers = 2;
  const auto r = ex::run_jobs({sh(wait_for(a, b), dir_ / "a.log"), sh(wait_for(b, a), dir_ / "b.log")}, two);
  EXPECT_EQ(r[0].exit_code, 0);
  EXPECT_EQ(r[1].exit_code, 0);
  // One worker: the second starts after the first ended.
  const std::string order = (dir_ / "order").string();
  const auto mark = [&](const std::string& n) {
    return "echo start " + n + " >> " + order + "; sleep 0.2; echo end " + n + " >> " + order;
  };
  ex::PoolOptions one;
  one.workers = 1;
  ex::run_jobs({sh(mark("1"), dir_ / "1.log"), sh(mark("2"), dir_ / "2.log")}, one);
  EXPECT_EQ(slurp(order), "start 1\nend 1\nstart 2\nend 2\n");
}

TEST_F(Workers, SigtermStopsStartingAndEndsTheRunning) {
  ex::PoolOptions o;
  o.workers = 1;
  o.tick_s = 0.0;
  bool raised = false;
  o.on_tick = [&] {
    if (!raised) raised = true, std::raise(SIGTERM);  // as a batch system's time limit would
  };
  int stop_signal = 0;
  const auto r = ex::run_jobs({sh("sleep 20", dir_ / "1.log"), sh("exit 0", dir_ / "2.log")}, o, &stop_signal);
  EXPECT_EQ(stop_signal, SIGTERM);
  EXPECT_TRUE(r[0].started);
  EXPECT_EQ(r[0].exit_code, 128 + SIGTERM);
  EXPECT_FALSE(r[1].started);
  EXPECT_FALSE(fs::exists(dir_ / "2.log"));
}

TEST_F(Workers, CaptureAndLastLine) {
  std::string out;
  EXPECT_EQ(ex::run_capture({"sh", "-c", "echo job 42; echo warn >&2"}, &out), 0);
  EXPECT_EQ(out, "job 42\nwarn\n");
  EXPECT_EQ(ex::run_capture({"false"}, &out), 1);
  EXPECT_EQ(ex::run_capture({"no-such-program-here"}, &out), 127);
  std::ofstream(dir_ / "log") << "first\n  t = 1.0\r  t = 2.0\ndsmcl: bad key\n\n  \n";
  EXPECT_EQ(ex::last_line((dir_ / "log").string()), "dsmcl: bad key");
  std::ofstream(dir_ / "log2") << "a\n  t = 1.0\r  t = 2.0\n";
  EXPECT_EQ(ex::last_line((dir_ / "log2").string()), "  t = 2.0");
}

TEST(Progress, Text) {
  EXPECT_EQ(ex::progress_text(3, 10, 1, 30.0, 3, 7, false), "sweep: 3/10 runs, 1 failed, elapsed 0:30, ETA 1:10");
  EXPECT_EQ(ex::progress_text(3, 10, 0, 30.0, 2, 7, true),
            "[########....................]  3/10 runs  elapsed 0:30  ETA 1:45");
  EXPECT_EQ(ex::progress_text(0, 4, 0, 1.0, 0, 4, false), "sweep: 0/4 runs, elapsed 0:01, ETA --");
  EXPECT_EQ(ex::format_duration(3725.4), "1:02:05");
  EXPECT_EQ(ex::format_duration(7.0), "0:07");
}

// ---- the figure

class Figure : public RunFolders {};

TEST_F(Figure, IsAPngOrAPdfWrittenAtomically) {
  const std::vector<ex::RunData> runs = {run("office", 1, {0.0, 0.5, 1.0}, {{"kld", {5, 1, 0.1}}, {"beam", {6, 2, 0.2}}}),
                                         run("office", 2, {0.0, 0.5, 1.0}, {{"kld", {4, 2, 0.1}}, {"beam", {7, 1, 0.3}}})};
  const ex::Aggregate a = ex::aggregate(runs, {{}, {}}, ex::Metric::error);
  ex::FigureOptions o;
  o.y_label = ex::axis_label(ex::Metric::error);
  o.title = "test";
  o.out_file = (dir_ / "f.png").string();
  ex::draw_figure(a.curves, o);
  const std::string png = slurp(o.out_file);
  ASSERT_GT(png.size(), 10000u);  // a 1500 x 900 picture with text, not an empty page
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  o.out_file = (dir_ / "f.pdf").string();
  o.log_y = true;
  ex::draw_figure(a.curves, o);
  EXPECT_EQ(slurp(o.out_file).substr(0, 5), "%PDF-");
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
  o.out_file = (dir_ / "f.jpg").string();
  EXPECT_EQ(input_error_of([&] { ex::draw_figure(a.curves, o); }).rfind("--out: ", 0), 0u);
  o.out_file = (dir_ / "no/such/f.png").string();
  EXPECT_NE(input_error_of([&] { ex::draw_figure(a.curves, o); }).find("does not exist"), std::string::npos);
}

}  // namespace
