// Camera detections in the filter, on the symmetric worlds (issue 13's
// "done when"): a world identical under a half turn, where laser-only MCL
// ends in either half. symmetric_corridor: one camera the robot passes;
// symmetric_unseen: a camera that only the robot's mirror image would pass,
// so only negative detections can tell. 20 seeds each, the count.
// And office_kidnap: recovery time with and without cameras.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cameras/calibration_file.h"
#include "run_folder/events_csv.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"
#include "shipped_run.h"

namespace scenarios {
namespace {

// Right half: the mirror pose is metres away (5.9 m and more here); 1 m
// leaves room for any tracking error.
constexpr double kRightHalfM = 1.0;

// Per localizer: seeds whose final position error is within kRightHalfM.
std::map<std::string, int> right_half_counts(const std::string& scenario, int seeds) {
  std::map<std::string, int> right;
  const auto dir = testing_util::scratch_dir("camera_fusion_" + scenario);
  for (int seed = 1; seed <= seeds; ++seed) {
    const RunResult r = run_shipped(scenario, static_cast<std::uint64_t>(seed), {}, dir);
    for (std::size_t i = 0; i < r.localizers.size(); ++i)
      right[r.localizers[i]] += r.summaries[i].final_error_m < kRightHalfM ? 1 : 0;
  }
  for (const auto& [name, n] : right)
    std::printf("%s: %s in the right half in %d of %d seeds\n", scenario.c_str(), name.c_str(), n, seeds);
  return right;
}

TEST(CameraFusion, SymmetricCorridorOneCameraSettlesTheHalf) {
  const auto right = right_half_counts("symmetric_corridor", 20);
  EXPECT_GE(right.at("laser+cameras"), 19);
  EXPECT_GE(right.at("laser+cameras+negative"), 19);
  // Laser alone cannot know: the mirror half wins about half the time.
  EXPECT_LE(right.at("laser"), 16);
}

TEST(CameraFusion, SymmetricUnseenOnlyNegativeDetectionsTellTheHalves) {
  const auto right = right_half_counts("symmetric_unseen", 20);
  EXPECT_GE(right.at("laser+cameras+negative"), 18);
  // No positive detection ever comes: no better than laser alone, which
  // cannot tell the halves (a coin flip: at most 16 of 20 at p < 0.01).
  EXPECT_LE(right.at("laser+cameras"), 16);
  EXPECT_LE(right.at("laser"), 16);
}

// office_kidnap over 20 seeds: recovery time (s from the kidnap to being
// within 0.3 m again for good) per localizer, never when it did not.
TEST(CameraFusion, KidnapRecoveryWithAndWithoutCameras) {
  const auto dir = testing_util::scratch_dir("camera_fusion_kidnap");
  constexpr int kSeeds = 20;
  std::map<std::string, std::vector<double>> times;
  std::map<std::string, int> never;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const RunResult r = run_shipped("office_kidnap", static_cast<std::uint64_t>(seed), {}, dir);
    for (std::size_t i = 0; i < r.localizers.size(); ++i) {
      const auto& rec = r.summaries[i].recoveries;
      ASSERT_EQ(rec.size(), 1u) << r.localizers[i];
      if (rec[0].recovered_at_s) times[r.localizers[i]].push_back(*rec[0].recovered_at_s - rec[0].kidnap_at_s);
      else ++never[r.localizers[i]];
    }
  }
  std::map<std::string, double> median;
  for (auto& [name, t] : times) {
    std::sort(t.begin(), t.end());
    median[name] = t[t.size() / 2];
    std::printf("office_kidnap: %s recovered in %zu of %d seeds; recovery time median %.1f s, range %.1f-%.1f s\n",
                name.c_str(), t.size(), kSeeds, median[name], t.front(), t.back());
  }
  // Augmented MCL recovers on its own, the camera localizers at their first
  // detection. Laser alone, measured: 119 of seeds 1-120, median 11.5 s
  // after the kidnapping (11.4 s over seeds 61-120, where the polar draws
  // the motion model used before took 13.2 s and recovered in all 120).
  // Seed 7 is the one: it ends on the office's mirror image (the office is
  // nearly symmetric under a half turn), which its scans fit about as well
  // as the truth; the cameras tell them apart. At a miss rate of 1 in 120,
  // one miss in 20 seeds happens 15% of the time and two 1%: 19 is the bar.
  EXPECT_GE(times["laser"].size(), 19u);
  EXPECT_EQ(times["laser+cameras"].size(), 20u);
  EXPECT_EQ(times["laser+cameras+negative"].size(), 20u);
  EXPECT_LT(median["laser+cameras"], 0.5 * median["laser"]);
  EXPECT_LT(median["laser+cameras+negative"], 0.5 * median["laser"]);
  EXPECT_GE(never["no_recovery"], 15);
}

// office_online: both cameras start unknown and calibrate from
// laser+cameras' own estimate as the robot weaves through them (seed 1).
TEST(CameraFusion, OnlineCalibrationThenDetections) {
  const auto dir = testing_util::scratch_dir("camera_fusion_online");
  const RunResult r = run_shipped("office_online", std::nullopt, {"duration=500"}, dir);
  // events.csv: one `calibrated` line per camera, with its figures.
  std::map<std::string, double> calibrated_at;
  for (const run_folder::EventsCsvRow& row : run_folder::read_events_csv((dir / "run" / "events.csv").string())) {
    const world::Event& e = row.event;
    if (e.kind != "calibrated") continue;
    calibrated_at[e.source] = e.stamp;
    std::printf("office_online: %.6f calibrated %s: %s\n", e.stamp, e.source.c_str(), e.detail.c_str());
  }
  ASSERT_EQ(calibrated_at.size(), 2u);
  const cameras::CalibrationFile f = cameras::load_calibration_file((dir / "run" / "calibration.yaml").string());
  ASSERT_EQ(f.cameras.size(), 2u);
  for (const auto& c : f.cameras) {
    EXPECT_EQ(c.pairs + c.outliers, 200u) << c.name;
    ASSERT_TRUE(c.floor_rms_m.has_value());
    // The robot's own estimate: centimetres, as dsmcl calibrate --pose-source estimate.
    EXPECT_LT(*c.floor_rms_m, 0.08) << c.name;
  }
  const double first_calibrated = std::min(calibrated_at["west"], calibrated_at["east"]);
  for (std::size_t i = 0; i < r.localizers.size(); ++i) {
    const LocalizerSummary& x = r.summaries[i];
    if (r.localizers[i] == "laser") {
      EXPECT_EQ(x.detections_applied, 0u);
      continue;
    }
    // Nothing from a camera until it is calibrated, then its detections.
    ASSERT_TRUE(x.first_detection_s.has_value()) << r.localizers[i];
    EXPECT_GE(*x.first_detection_s + 1e-9, first_calibrated);
    EXPECT_GT(x.detections_applied, 100u);
    EXPECT_LT(x.final_error_m, 0.1);
  }
}

}  // namespace
}  // namespace scenarios
