// Runs every shipped scenario with its fixed seed and asserts on the run
// folder (summary.json, metrics.csv): the accuracy bounds of issue 7.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

struct RunFolder {
  YAML::Node summary;  // JSON is YAML
  std::string metrics;
};

RunFolder run(const std::string& name, const std::vector<std::string>& sets = {}, const std::string& tag = "") {
  scenarios::LoadOptions lo;
  lo.overrides = sets;
  const auto s = scenarios::load_scenario(std::string(DSMCL_SOURCE_DIR) + "/scenarios/" + name + ".yaml", lo);
  scenarios::RunOptions ro;
  ro.out_dir = (testing_util::scratch_dir("runs") / (name + tag)).string();
  ro.overwrite = true;
  ro.progress = false;
  scenarios::run_scenario(s, ro);
  std::stringstream ss;
  ss << std::ifstream(ro.out_dir + "/metrics.csv").rdbuf();
  return {YAML::LoadFile(ro.out_dir + "/summary.json"), ss.str()};
}

// The particle counts of one localizer's rows, in order.
std::vector<int> particle_counts(const std::string& metrics, const std::string& localizer) {
  std::vector<int> out;
  std::stringstream ss(metrics);
  std::string line;
  std::getline(ss, line);
  while (std::getline(ss, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) f.push_back(x);
    if (f.size() >= 13 && f[1] == localizer) out.push_back(std::stoi(f[11]));
  }
  return out;
}

double num(const YAML::Node& n) { return n.IsNull() ? -1.0 : n.as<double>(); }

}  // namespace

TEST(ShippedScenarios, OfficeTrackingIsAccurate) {
  const RunFolder r = run("office_tracking");
  ASSERT_TRUE(r.summary["complete"].as<bool>());
  for (const auto& name : {"kld", "fixed_2000"}) {
    SCOPED_TRACE(name);
    const auto l = r.summary["localizers"][name];
    EXPECT_DOUBLE_EQ(num(l["converged_at_s"]), 0.0);
    EXPECT_LE(num(l["rmse_after_convergence_m"]), 0.05);
    EXPECT_LE(num(l["heading_rmse_after_convergence_deg"]), 1.0);
  }
}

TEST(ShippedScenarios, OfficeGlobalConvergesAndKldShrinks) {
  const RunFolder r = run("office_global");
  ASSERT_TRUE(r.summary["complete"].as<bool>());
  const auto lf = r.summary["localizers"]["likelihood_field"];
  EXPECT_GE(num(lf["converged_at_s"]), 0.0);
  EXPECT_LE(num(lf["converged_at_s"]), 15.0);
  EXPECT_LE(num(lf["rmse_after_convergence_m"]), 0.10);
  const auto beam = r.summary["localizers"]["beam"];
  EXPECT_GE(num(beam["converged_at_s"]), 0.0);
  EXPECT_LE(num(beam["converged_at_s"]), 30.0);
  const auto counts = particle_counts(r.metrics, "likelihood_field");
  ASSERT_FALSE(counts.empty());
  const auto spec = scenarios::load_scenario(std::string(DSMCL_SOURCE_DIR) + "/scenarios/office_global.yaml");
  EXPECT_EQ(static_cast<std::size_t>(counts.front()), spec.localizers[0].config.max_particles);
  EXPECT_LT(counts.back(), 2 * static_cast<int>(spec.localizers[0].config.min_particles));
}

TEST(ShippedScenarios, OfficeKidnapRecovers) {
  const RunFolder r = run("office_kidnap");
  ASSERT_TRUE(r.summary["complete"].as<bool>());
  EXPECT_EQ(r.summary["events"]["kidnap"].as<int>(), 1);
  const auto rec = r.summary["localizers"]["laser"]["recoveries"];
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_GE(num(rec[0]["recovery_time_s"]), 0.0);
  EXPECT_LE(num(rec[0]["recovery_time_s"]), 30.0);
}

TEST(ShippedScenarios, SameSeedSameNumbersBitForBit) {
  // A global start (the most particles and randomness) without office_global's
  // beam model, whose ray table takes seconds to build.
  const RunFolder a = run("office_tracking", {"duration=8", "init={mode: global}"}, "_a");
  const RunFolder b = run("office_tracking", {"duration=8", "init={mode: global}"}, "_b");
  EXPECT_EQ(a.metrics, b.metrics);
  const RunFolder c = run("office_tracking", {"duration=8", "init={mode: global}", "seed=2"}, "_c");
  EXPECT_NE(a.metrics, c.metrics);
}
