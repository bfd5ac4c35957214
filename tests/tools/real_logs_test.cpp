// Issue 6's acceptance figures on the shipped real logs, through `dsmcl map`
// and `dsmcl replay` exactly as a user runs them, with our defaults:
// - Intel lab: tracking from the first reference pose with the raw odometry,
//   median <= 6 cm, p95 <= 17 cm and never diverging, in every seed; global
//   localization from a uniform start converges;
// - UoB lgfloor bag: global localization converges within 15 s, then >= 80%
//   of the beams end within 10 cm of a map obstacle, in every seed, with the
//   defaults (issue 16) and with the localizer tuned on this bag
//   (scenarios/localizers/dense_laser.yaml: a regression guard).
// Skipped, and said so, when ../shared/data is absent.

#include <gtest/gtest.h>

#include "shared_data.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(DSMCL_SHARED_DIR) + "/data/real";
const std::string kIntelLog = kData + "/intel_lab/intel-corrected.log";
const std::string kUobBag = kData + "/uob_lgfloor/lgfloor2.bag";
const std::string kUobMap = kData + "/uob_lgfloor/lgfloor.yaml";

fs::path work_dir() { return testing_util::scratch_dir("real_logs_test"); }

void dsmcl(const std::string& args) {
  const std::string cmd = std::string(DSMCL_BINARY) + " " + args + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

// The error_m column of a run folder's metrics.csv, sorted.
std::vector<double> sorted_errors(const fs::path& run) {
  std::vector<double> errors;
  for (const run_folder::MetricsCsvRow& r :
       run_folder::read_metrics_csv((run / "metrics.csv").string(), {run_folder::MetricsColumn::error_m}))
    errors.push_back(r.values.error_m);
  std::sort(errors.begin(), errors.end());
  return errors;
}

double quantile(const std::vector<double>& sorted, double q) {
  return sorted[static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5)];
}

run_folder::Summary summary(const fs::path& run) { return run_folder::read_summary_json((run / "summary.json").string()); }

// One localizer's figures in the run's summary.json (a test failure when it is not there).
run_folder::LocalizerSummary localizer_summary(const fs::path& run, const std::string& name = "mcl") {
  const run_folder::Summary s = summary(run);
  const run_folder::SummaryLocalizer* l = s.localizer(name);
  if (!l) throw std::runtime_error((run / "summary.json").string() + ": no localizer " + name);
  return l->figures;
}

class IntelLab : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(kIntelLog)) return;
    map_ = (work_dir() / "intel.yaml").string();
    dsmcl("map --log " + kIntelLog + " --out " + map_);
  }
  void SetUp() override {
    DSMCL_REQUIRE_SHARED_FILE(kIntelLog);
  }
  static fs::path replay(const std::string& init, int seed, const std::string& tag = "", const std::string& extra = "") {
    const fs::path out = work_dir() / ("intel_" + init + tag + "_" + std::to_string(seed));
    dsmcl("replay --log " + kIntelLog + " --map " + map_ + " --init " + init + " --seed " + std::to_string(seed) +
          " --out " + out.string() + " --overwrite --quiet " + extra);
    return out;
  }
  static std::string map_;
};
std::string IntelLab::map_;

TEST_F(IntelLab, TrackingFromTheFirstPoseMeetsTheTargetsInEverySeed) {
  for (int seed = 1; seed <= 5; ++seed) {
    const std::vector<double> e = sorted_errors(replay("first", seed));
    ASSERT_EQ(e.size(), 910u) << "one row per scan";
    // Measured, seeds 1-20: median 5.2 cm (worst seed 5.3), p95 13.5 cm (worst 14.3), max 0.32 m.
    EXPECT_LE(quantile(e, 0.5), 0.06) << "seed " << seed;
    EXPECT_LE(quantile(e, 0.95), 0.17) << "seed " << seed;
    EXPECT_LT(e.back(), 0.5) << "seed " << seed << " diverged";
  }
}

// Issue 16's figure: 20 sign-flip stretches of 1-7 s (the odometry reports
// the opposite of each increment) injected into the log's raw odometry,
// drawn from the seed. Tracking from the first pose stays within 0.3 m for
// at least 99% of the scans and its p95 is at most 1.5x the fault-free
// run's, in each of seeds 1-5. Measured: 99.8-100% within 0.3 m, p95
// 13.0-13.8 cm against 12.8-13.7 cm fault free (the odometry check,
// localization/README.md); without the check 66-80%, lost for good.
TEST_F(IntelLab, TrackingThroughSignFlippedOdometryInEverySeed) {
  const std::string flips = "--log-option 'odometry_faults={sign_flips: {count: 20, duration: [1, 7]}}'";
  for (int seed = 1; seed <= 5; ++seed) {
    const std::vector<double> clean = sorted_errors(replay("first", seed, "_fault_free"));
    const fs::path run = replay("first", seed, "_flips", flips);
    const std::vector<double> e = sorted_errors(run);
    ASSERT_EQ(e.size(), 910u) << "one row per scan";
    ASSERT_GT(summary(run).extra_numbers.at("log_odometry_faulty"), 200.0)
        << "the flips reached the odometry";
    const double within = static_cast<double>(std::upper_bound(e.begin(), e.end(), 0.3) - e.begin()) / e.size();
    std::printf("[ figures  ] seed %d: %.2f%% within 0.3 m, p95 %.1f cm (fault free %.1f cm), max %.2f m\n", seed,
                100.0 * within, 100.0 * quantile(e, 0.95), 100.0 * quantile(clean, 0.95), e.back());
    EXPECT_GE(within, 0.99) << "seed " << seed;
    EXPECT_LE(quantile(e, 0.95), 1.5 * quantile(clean, 0.95)) << "seed " << seed;
  }
}

TEST_F(IntelLab, GlobalLocalizationConverges) {
  constexpr double kFirstScan = 32.9;  // s, the log's first FLASER
  for (int seed = 1; seed <= 3; ++seed) {
    const run_folder::LocalizerSummary s = localizer_summary(replay("global", seed));
    ASSERT_TRUE(s.converged_at_s) << "seed " << seed;
    // Measured, seeds 1-12: 9.3-18.1 s after the first scan, RMSE 7.1-7.3 cm
    // (with the polar draws the motion model used before: 9.3-53.0 s).
    EXPECT_LE(*s.converged_at_s - kFirstScan, 60.0) << "seed " << seed;
    ASSERT_TRUE(s.rmse_after_convergence_m) << "seed " << seed;
    EXPECT_LE(*s.rmse_after_convergence_m, 0.12) << "seed " << seed;
  }
}

// The fit the map allows on this bag is about 82% of the valid beams within
// 10 cm of a map obstacle (the best pose near each estimate; people and
// furniture the map lacks hold back the rest, sim/logs/README.md "Fit to
// the map"), so 80% needs near-perfect tracking.
constexpr double kUobLogSeconds = 163.0;

// Issue 16's UoB target with the defaults, augmented MCL on: confident
// within 15 s, then >= 80% of the beams within 10 cm of the map, in each of
// seeds 1-10. What does it: the tracking field (sigma 0.08, z_rand 0.5)
// weighs once the track is precise, and the occluded-beams rule keeps a
// crowd from reading as a kidnapping (localization/README.md "One field to
// find the robot, a sharper one to track it"). Measured: confident from
// 5.0-5.7 s, 80.9-81.7% after, 78.9-79.5% over the run; before these
// defaults 135.6-148.3 s and 67.6-70.5%. Over the whole run, the target
// less what 15 s of an unconverged start can cost (as the dense_laser guard
// below): 0.80 * (1 - 15/163).
TEST(UobLgfloor, TheDefaultsConvergeWithin15sThenBeamsFitTheMap) {
  DSMCL_REQUIRE_SHARED_FILE(kUobBag);
  constexpr double kTarget = 0.80;
  constexpr double kConvergedBy = 15.0;
  for (int seed = 1; seed <= 10; ++seed) {
    const fs::path out = work_dir() / ("uob_" + std::to_string(seed));
    dsmcl("replay --log " + kUobBag + " --map " + kUobMap + " --init global --seed " + std::to_string(seed) +
          " --out " + out.string() + " --overwrite --quiet");
    const run_folder::LocalizerSummary s = localizer_summary(out);
    ASSERT_TRUE(s.confident_from_s) << "seed " << seed << " never converged";
    EXPECT_LE(*s.confident_from_s, kConvergedBy) << "seed " << seed;
    // beams_within_10cm: from confident_from_s on.
    ASSERT_TRUE(s.beams_within_10cm && s.beams_within_10cm_whole_run) << "seed " << seed;
    EXPECT_GE(*s.beams_within_10cm, kTarget) << "seed " << seed;
    EXPECT_GE(*s.beams_within_10cm_whole_run, kTarget * (1.0 - kConvergedBy / kUobLogSeconds))
        << "seed " << seed;
  }
}

// A regression guard, not evidence that dense_laser.yaml suits other robots:
// the file was tuned on this one bag, and this checks it on the same bag.
// Bounds: the target (>= 80% after convergence); convergence within
// the first 15 s of 163 (5.0-7.2 s measured in seeds 1-80); over the whole
// run the target less what 15 s of an unconverged start can cost (15/163 of
// the run at no fit: 0.80 * (1 - 15/163) = 0.73; measured 79.0-79.9%).
// Seeds 18 and 19 are in the list because they failed before the tune (the
// default translation noise alpha3 0.1 lost them at 125-145 s, 79.3-79.5%):
// they guard the file's alpha3 0.03.
TEST(UobLgfloor, DenseLaserRegressionGuardOnItsTuningBag) {
  DSMCL_REQUIRE_SHARED_FILE(kUobBag);
  const std::string localizer = std::string(DSMCL_SOURCE_DIR) + "/scenarios/localizers/dense_laser.yaml";
  constexpr double kTarget = 0.80;
  constexpr double kConvergedBy = 15.0;
  for (int seed : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 18, 19}) {
    const fs::path out = work_dir() / ("uob_dense_" + std::to_string(seed));
    dsmcl("replay --log " + kUobBag + " --map " + kUobMap + " --localizer " + localizer + " --init global --seed " +
          std::to_string(seed) + " --out " + out.string() + " --overwrite --quiet");
    const run_folder::LocalizerSummary s = localizer_summary(out, "dense_laser");
    ASSERT_TRUE(s.confident_from_s) << "seed " << seed << " never converged";
    EXPECT_LE(*s.confident_from_s, kConvergedBy) << "seed " << seed;
    ASSERT_TRUE(s.beams_within_10cm && s.beams_within_10cm_whole_run) << "seed " << seed;
    EXPECT_GE(*s.beams_within_10cm, kTarget) << "seed " << seed;
    EXPECT_GE(*s.beams_within_10cm_whole_run, kTarget * (1.0 - kConvergedBy / kUobLogSeconds))
        << "seed " << seed;
  }
}

}  // namespace
