// Camera detections in the filter, on the symmetric worlds (issue 13's
// "done when"): a world identical under a half turn, where laser-only MCL
// ends in either half. symmetric_corridor: one camera the robot passes;
// symmetric_unseen: a camera that only the robot's mirror image would pass,
// so only negative detections can tell. 20 seeds each, the count.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"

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
    LoadOptions lo;
    lo.seed = static_cast<std::uint64_t>(seed);
    lo.overrides = {"outputs.snapshot_times=[]"};  // only the figures
    const Scenario s = load_scenario(std::string(DSMCL_SOURCE_DIR) + "/scenarios/" + scenario + ".yaml", lo);
    RunOptions ro;
    ro.out_dir = (dir / "run").string();
    ro.overwrite = true;
    ro.progress = false;
    const RunResult r = run_scenario(s, ro);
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

}  // namespace
}  // namespace scenarios
