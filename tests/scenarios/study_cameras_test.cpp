// The camera-count study's finding (issue 14; scenarios/study_cameras.yaml,
// docs/results.md section 2): global localization in the paper's corridor of
// identical offices gets faster with every camera added, and the first
// camera buys the most: beyond four (one per 14 m of corridor) each extra
// camera saves a few seconds. Seed 1, the five starts of the study, 100 s
// (a run that has not converged by then counts as 100 s).

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "scratch_dir.h"
#include "shipped_run.h"

namespace scenarios {
namespace {

constexpr double kDuration = 100.0;
const std::vector<std::string> kStarts{"[10,5,0]", "[18,5,0]", "[26,5,0]", "[34,5,0]", "[42,5,0]"};

// Mean convergence time over the starts: of the laser-only filter for layout
// "0", of the camera filter otherwise (one localizer per run: half the time).
double mean_convergence_s(const std::string& layout, const std::filesystem::path& dir) {
  const std::string localizer = layout == "0" ? "[{name: laser}]"
                                              : "[{name: laser+cameras, camera_detections: {use: positive}}]";
  double sum = 0.0;
  for (const std::string& start : kStarts) {
    const RunResult r = run_shipped("study_cameras", 1,
                                    {"duration=" + std::to_string(kDuration), "camera_layout=\"" + layout + "\"",
                                     "robot.start=" + start, "localizers=" + localizer},
                                    dir);
    const auto& converged = r.summaries.at(0).converged_at_s;
    std::printf("layout %s, start %s: %s s\n", layout.c_str(), start.c_str(),
                converged ? std::to_string(*converged).c_str() : "never in 100");
    sum += converged.value_or(kDuration);
  }
  return sum / static_cast<double>(kStarts.size());
}

TEST(StudyCameras, MoreCamerasLocalizeSoonerUpToAPoint) {
  const auto dir = testing_util::scratch_dir("study_cameras");
  std::map<std::string, double> mean;
  for (const std::string layout : {"0", "1", "2", "4", "8"}) mean[layout] = mean_convergence_s(layout, dir);
  for (const auto& [layout, s] : mean) std::printf("%s cameras: %.1f s on average\n", layout.c_str(), s);

  // Every doubling helps (measured: 88, 44, 30, 15, 3.8 s). One camera must
  // save at least 20 s: a third of the laser-only time at the best start
  // (53 s), well above the 1-2 s the seed alone moves a mean of five runs.
  EXPECT_LT(mean["1"], mean["0"] - 20.0);
  EXPECT_LT(mean["2"], mean["1"]);
  EXPECT_LT(mean["4"], mean["2"]);
  EXPECT_LT(mean["8"], mean["4"]);
  // Up to a point: the first camera saves more than ten times what each of
  // cameras five to eight saves (measured 44 s against 2.8 s, 16x). Ten is a
  // choice, not the issue's: an order of magnitude is what "diminishing" means
  // here, and it leaves room for the seed.
  const double first = mean["0"] - mean["1"];
  const double each_of_last_four = (mean["4"] - mean["8"]) / 4.0;
  EXPECT_GT(first, 10.0 * each_of_last_four);
}

}  // namespace
}  // namespace scenarios
