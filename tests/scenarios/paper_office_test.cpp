// The paper's experiment (issue 13's "done when"): global localization in
// scenarios/paper_office.yaml, a corridor of identical offices, 20 seeds.
// With camera detections the filter converges at the first detection (60-65 s
// in; sensor resetting puts particles where the camera saw the robot even
// when none were left there); laser alone converges later (when the lobby
// comes into range) or never.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"
#include "shipped_run.h"

namespace scenarios {
namespace {

struct SeedFigures {
  std::map<std::string, std::optional<double>> converged_at_s;
  std::map<std::string, std::optional<double>> first_detection_s;
};

SeedFigures run_seed(int seed, const std::filesystem::path& dir) {
  const RunResult r = run_shipped("paper_office", static_cast<std::uint64_t>(seed), {}, dir);
  SeedFigures f;
  for (std::size_t i = 0; i < r.localizers.size(); ++i) {
    f.converged_at_s[r.localizers[i]] = r.summaries[i].converged_at_s;
    f.first_detection_s[r.localizers[i]] = r.summaries[i].first_detection_s;
  }
  return f;
}

std::string text(const std::optional<double>& v) { return v ? std::to_string(*v).substr(0, 5) : "never"; }

TEST(PaperOffice, CamerasConvergeAtTheFirstDetectionLaserLater) {
  const auto dir = testing_util::scratch_dir("paper_office");
  constexpr int kSeeds = 20;
  int cameras_at_detection = 0, negative_at_detection = 0, laser_later = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const SeedFigures f = run_seed(seed, dir);
    const auto first = f.first_detection_s.at("laser+cameras");
    ASSERT_TRUE(first.has_value()) << "seed " << seed << ": the corridor camera never saw the robot";
    // The paper: the first detection comes 60-80 s in.
    EXPECT_GE(*first, 60.0);
    EXPECT_LE(*first, 80.0);
    const auto cam = f.converged_at_s.at("laser+cameras");
    const auto neg = f.converged_at_s.at("laser+cameras+negative");
    const auto laser = f.converged_at_s.at("laser");
    const bool cam_ok = cam && *cam <= *first + 2.0;
    cameras_at_detection += cam_ok;
    negative_at_detection += neg && *neg <= *first + 2.0;
    // Later than the camera filter's bound, or never.
    laser_later += !laser || *laser > *first + 2.0;
    std::printf("seed %2d: first detection %s s; converged: laser %s, laser+cameras %s, +negative %s\n", seed,
                text(first).c_str(), text(laser).c_str(), text(cam).c_str(), text(neg).c_str());
  }
  std::printf("paper_office: laser+cameras converged by the first detection + 2 s in %d of %d seeds, "
              "+negative in %d, laser later or never in %d of %d\n",
              cameras_at_detection, kSeeds, negative_at_detection, laser_later, kSeeds);
  EXPECT_GE(cameras_at_detection, 19);
  EXPECT_GE(negative_at_detection, 19);
  EXPECT_GE(laser_later, 19);
}

}  // namespace
}  // namespace scenarios
