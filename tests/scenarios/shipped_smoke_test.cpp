// Every scenario file in scenarios/ (found when the test starts, so a new
// one is covered without a line here) loads and runs its first 8 seconds
// into a run folder: summary.json with every localizer of the file (of every
// robot, in a team), and metrics.csv rows of each, none 8 s past the first. One ctest case a
// scenario, so `ctest -j` spreads them. What a scenario's run must achieve is the
// business of its own test (scenario_runs_test.cpp and the others).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"
#include "shared_data.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> shipped_scenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(std::string(DSMCL_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, RunsItsFirstSecondsIntoACompleteRunFolder) {
  const std::string file = std::string(DSMCL_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml";
  // A log source's log is in ../shared, which not every clone has.
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find("\nsource:") != std::string::npos) DSMCL_REQUIRE_SHARED_FILE(std::string(DSMCL_SHARED_DIR) + "/data");
  const scenarios::Scenario s = scenarios::load_scenario(file);
  scenarios::RunOptions ro;
  ro.out_dir = (testing_util::scratch_dir("shipped_smoke") / GetParam()).string();
  ro.overwrite = true;
  ro.progress = false;
  ro.stop_at_s = 8.0;
  scenarios::run_scenario(s, ro);

  const run_folder::Summary summary = run_folder::read_summary_json(ro.out_dir + "/summary.json");
  // Every robot runs every localizer; a team's entries are "<robot>_<localizer>".
  ASSERT_EQ(summary.localizers.size(), s.localizers.size() * s.robots.size());
  const auto rows = run_folder::read_metrics_csv(ro.out_dir + "/metrics.csv");
  for (const scenarios::LocalizerSpec& l : s.localizers) {
    SCOPED_TRACE(l.name);
    for (const scenarios::RobotSpec& r : s.robots)
      EXPECT_NE(summary.localizer(s.team() ? r.id + "_" + l.name : l.name), nullptr) << r.id;
    const std::vector<run_folder::MetricsRow> mine = run_folder::rows_of(rows, l.name);
    ASSERT_FALSE(mine.empty());
    // From the first row: a replay's t is the log's own stamp.
    for (const run_folder::MetricsRow& r : mine) {
      EXPECT_LE(r.t - mine.front().t, 8.0 + 1e-6);
      EXPECT_GT(r.particles, 0u);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenario, ::testing::ValuesIn(shipped_scenarios()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(ShippedScenarioList, HasEveryScenarioFile) {
  const std::vector<std::string> names = shipped_scenarios();
  EXPECT_GE(names.size(), 10u);  // the ten shipped today; more may come
  EXPECT_NE(std::find(names.begin(), names.end(), "paper_office"), names.end());
}

}  // namespace
