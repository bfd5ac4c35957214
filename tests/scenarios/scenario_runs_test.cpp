// Runs every shipped scenario with its fixed seed and asserts on the run
// folder (summary.json, metrics.csv): the accuracy bounds of issue 7.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "run_folder/metrics_csv.h"
#include "run_folder/summary_json.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;

namespace {

struct RunFolder {
  run_folder::Summary summary;
  std::string metrics;  // metrics.csv's bytes
  std::string dir;

  const run_folder::LocalizerSummary& localizer(const std::string& name) const {
    const run_folder::SummaryLocalizer* l = summary.localizer(name);
    if (!l) throw std::runtime_error("no localizer " + name + " in " + dir);
    return l->figures;
  }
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
  return {run_folder::read_summary_json(ro.out_dir + "/summary.json"), ss.str(), ro.out_dir};
}

// The particle counts of one localizer's rows, in order.
std::vector<int> particle_counts(const RunFolder& r, const std::string& localizer) {
  std::vector<int> out;
  for (const run_folder::MetricsRow& row : run_folder::rows_of(run_folder::read_metrics_csv(r.dir + "/metrics.csv"), localizer))
    out.push_back(static_cast<int>(row.particles));
  return out;
}

double num(const std::optional<double>& v) { return v ? *v : -1.0; }

}  // namespace

TEST(ShippedScenarios, OfficeTrackingIsAccurate) {
  const RunFolder r = run("office_tracking");
  ASSERT_TRUE(r.summary.complete);
  for (const auto& name : {"kld", "fixed_2000"}) {
    SCOPED_TRACE(name);
    const auto& l = r.localizer(name);
    EXPECT_DOUBLE_EQ(num(l.converged_at_s), 0.0);
    EXPECT_LE(num(l.rmse_after_convergence_m), 0.05);
    EXPECT_LE(num(l.heading_rmse_after_convergence_deg), 1.0);
  }
}

TEST(ShippedScenarios, OfficeGlobalConvergesAndKldShrinks) {
  const RunFolder r = run("office_global");
  ASSERT_TRUE(r.summary.complete);
  const auto& lf = r.localizer("likelihood_field");
  EXPECT_GE(num(lf.converged_at_s), 0.0);
  EXPECT_LE(num(lf.converged_at_s), 15.0);
  EXPECT_LE(num(lf.rmse_after_convergence_m), 0.10);
  const auto& beam = r.localizer("beam");
  EXPECT_GE(num(beam.converged_at_s), 0.0);
  EXPECT_LE(num(beam.converged_at_s), 30.0);
  const auto counts = particle_counts(r, "likelihood_field");
  ASSERT_FALSE(counts.empty());
  const auto spec = scenarios::load_scenario(std::string(DSMCL_SOURCE_DIR) + "/scenarios/office_global.yaml");
  EXPECT_EQ(static_cast<std::size_t>(counts.front()), spec.localizers[0].config.max_particles);
  EXPECT_LT(counts.back(), 2 * static_cast<int>(spec.localizers[0].config.min_particles));
}

TEST(ShippedScenarios, OfficeKidnapRecovers) {
  const RunFolder r = run("office_kidnap");
  ASSERT_TRUE(r.summary.complete);
  EXPECT_EQ(r.summary.events.count("kidnap") ? r.summary.events.at("kidnap") : 0, 1);
  const run_folder::SummaryLocalizer* laser = r.summary.localizer("laser");
  ASSERT_NE(laser, nullptr);
  const auto& rec = laser->recovery_times_s;
  ASSERT_EQ(rec.size(), 1u);
  EXPECT_GE(num(rec[0]), 0.0);
  EXPECT_LE(num(rec[0]), 30.0);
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
