// The sweep plan: --seeds, --vary and --shard parsing, the cartesian
// product, shards, sweep.json round trip, the Slurm script.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "experiments/sweep_plan.h"
#include "input_error_of.h"
#include "scratch_dir.h"

namespace ex = experiments;

namespace {

using testing_util::input_error_of;

TEST(Seeds, RangesAndLists) {
  EXPECT_EQ(ex::parse_seeds("1-3,7"), (std::vector<std::uint64_t>{1, 2, 3, 7}));
  EXPECT_EQ(ex::parse_seeds("5"), (std::vector<std::uint64_t>{5}));
  EXPECT_EQ(ex::parse_seeds("10, 2-3"), (std::vector<std::uint64_t>{10, 2, 3}));
  EXPECT_EQ(ex::parse_seeds("0-0"), (std::vector<std::uint64_t>{0}));
}

TEST(Seeds, BadTextNamesTheOptionAndTheItem) {
  for (const char* bad : {"", "3-1", "a", "1,,2", "1,", "-2", "1-x", "1.5", "1-2,2"}) {
    const std::string e = input_error_of([&] { ex::parse_seeds(bad); });
    EXPECT_EQ(e.rfind("--seeds: ", 0), 0u) << bad << " -> " << e;
  }
  EXPECT_NE(input_error_of([] { ex::parse_seeds("1-3,2"); }).find("seed 2 is given twice"), std::string::npos);
  EXPECT_NE(input_error_of([] { ex::parse_seeds("1,x"); }).find("'x'"), std::string::npos);
}

TEST(Seeds, FormatReadsBack) {
  for (const std::vector<std::uint64_t>& s :
       {std::vector<std::uint64_t>{1, 2, 3, 7}, {4}, {1, 2}, {9, 1, 2, 3}, {1, 3, 5}, {0, 1, 2, 3, 10, 11, 12}}) {
    EXPECT_EQ(ex::parse_seeds(ex::format_seeds(s)), s) << ex::format_seeds(s);
  }
  EXPECT_EQ(ex::format_seeds({1, 2, 3, 7}), "1-3,7");
  EXPECT_EQ(ex::format_seeds({1, 2}), "1,2");
}

TEST(Vary, SplitsAtTopLevelCommasOnly) {
  const ex::Vary v = ex::parse_vary("localizers.0.max_particles=500,1000, 2000");
  EXPECT_EQ(v.key, "localizers.0.max_particles");
  EXPECT_EQ(v.values, (std::vector<std::string>{"500", "1000", "2000"}));
  const ex::Vary p = ex::parse_vary("robot.start=[1, 2, 0],[3,4,0.5]");
  EXPECT_EQ(p.values, (std::vector<std::string>{"[1, 2, 0]", "[3,4,0.5]"}));
  const ex::Vary m = ex::parse_vary("init={mode: global},{mode: pose, pose: [1,2,0]}");
  EXPECT_EQ(m.values.size(), 2u);
  EXPECT_EQ(ex::parse_vary("duration=30").values, (std::vector<std::string>{"30"}));
}

TEST(Vary, BadTextNamesTheOption) {
  for (const char* bad : {"duration", "=1,2", "duration=", "duration=1,", "duration=1,,2", "robot.start=[1,2",
                          "robot.start=1]", "duration=1,1"}) {
    const std::string e = input_error_of([&] { ex::parse_vary(bad); });
    EXPECT_EQ(e.rfind("--vary: ", 0), 0u) << bad << " -> " << e;
  }
}

TEST(Shard, Parses) {
  const ex::Shard s = ex::parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  for (const char* bad : {"5/5", "1/0", "x", "1/", "/2", "-1/2", "1/2/3", "a/b"}) {
    const std::string e = input_error_of([&] { ex::parse_shard(bad); });
    EXPECT_EQ(e.rfind("--shard: ", 0), 0u) << bad << " -> " << e;
  }
}

ex::SweepPlan two_by_three() {
  return ex::make_plan("s.yaml", "office", {"duration=5"}, "",
                       {ex::parse_vary("a.x=1,2"), ex::parse_vary("b=p,q,r")}, {7, 8});
}

TEST(Plan, CartesianProductFirstKeySlowest) {
  const ex::SweepPlan p = two_by_three();
  ASSERT_EQ(p.conditions.size(), 6u);
  EXPECT_EQ(p.conditions[0].label, "a.x=1,b=p");
  EXPECT_EQ(p.conditions[1].label, "a.x=1,b=q");
  EXPECT_EQ(p.conditions[3].label, "a.x=2,b=p");
  EXPECT_EQ(p.conditions[5].folder, "a.x=2,b=r");
  ASSERT_EQ(p.runs.size(), 12u);
  EXPECT_EQ(p.runs[0].folder, "a.x=1,b=p/seed7");
  EXPECT_EQ(p.runs[1].folder, "a.x=1,b=p/seed8");
  EXPECT_EQ(p.runs[11].log, "logs/a.x=2,b=r/seed8.log");
  std::set<std::string> folders;
  for (const auto& r : p.runs) folders.insert(r.folder);
  EXPECT_EQ(folders.size(), 12u);
}

TEST(Plan, NothingVariedIsOneBaseCondition) {
  const ex::SweepPlan p = ex::make_plan("s.yaml", "office", {}, "", {}, {1, 2, 3});
  ASSERT_EQ(p.conditions.size(), 1u);
  EXPECT_EQ(p.conditions[0].folder, "base");
  EXPECT_EQ(p.conditions[0].label, "");
  EXPECT_EQ(p.runs[2].folder, "base/seed3");
}

TEST(Plan, FolderNamesAreSafeAndCollisionsRefused) {
  const ex::SweepPlan p = ex::make_plan("s.yaml", "o", {}, "", {ex::parse_vary("robot.start=[1, 2, 0]")}, {1});
  EXPECT_EQ(p.conditions[0].folder, "robot.start=_1__2__0_");
  EXPECT_EQ(p.conditions[0].label, "robot.start=[1, 2, 0]");
  const std::string e =
      input_error_of([] { ex::make_plan("s.yaml", "o", {}, "", {ex::parse_vary("name=a b,a/b")}, {1}); });
  EXPECT_NE(e.find("would share the folder 'name=a_b'"), std::string::npos) << e;
  EXPECT_NE(input_error_of([] { ex::make_plan("s", "o", {}, "", {ex::parse_vary("a=1"), ex::parse_vary("a=2")}, {1}); })
                .find("varied twice"),
            std::string::npos);
}

TEST(Plan, ShardsAreDisjointAndCoverEveryRun) {
  const ex::SweepPlan p = two_by_three();
  for (std::size_t n : {1u, 2u, 5u, 12u, 20u}) {
    std::vector<int> seen(p.runs.size(), 0);
    std::size_t largest = 0, smallest = p.runs.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto mine = ex::shard_runs(p, {i, n});
      for (std::size_t r : mine) ++seen[r];
      largest = std::max(largest, mine.size());
      smallest = std::min(smallest, mine.size());
    }
    for (std::size_t r = 0; r < p.runs.size(); ++r) EXPECT_EQ(seen[r], 1) << "run " << r << " of " << n << " shards";
    EXPECT_LE(largest - smallest, 1u) << n << " shards";
  }
  // Every n-th run: shard 1 of 4 gets runs 1, 5, 9.
  EXPECT_EQ(ex::shard_runs(p, {1, 4}), (std::vector<std::size_t>{1, 5, 9}));
}

TEST(Plan, RunArgumentsAreADsmclRun) {
  ex::SweepPlan p = two_by_three();
  p.calibration = "c.yaml";
  EXPECT_EQ(ex::run_arguments(p, p.runs[3], "D/x", false),
            (std::vector<std::string>{"run", "s.yaml", "--seed", "8", "--set", "duration=5", "--set", "a.x=1", "--set",
                                      "b=q", "--calibration", "c.yaml", "--out", "D/x", "--quiet"}));
  EXPECT_EQ(ex::run_arguments(p, p.runs[0], "D/y", true).back(), "--overwrite");
}

TEST(Plan, SweepJsonRoundTrips) {
  ex::SweepPlan p = two_by_three();
  p.sets.push_back("robot.start=[1, 2, \"x\\\\y\"]");
  p.calibration = "cal \"one\".yaml";
  const std::string text = ex::sweep_json(p);
  const auto dir = testing_util::scratch_dir("sweep_plan_test");
  const std::string file = (dir / "sweep.json").string();
  std::ofstream(file) << text;
  const ex::SweepPlan back = ex::read_sweep_json(file);
  EXPECT_EQ(ex::sweep_json(back), text);
  EXPECT_EQ(back.sets, p.sets);
  EXPECT_EQ(back.calibration, p.calibration);
  ASSERT_EQ(back.runs.size(), p.runs.size());
  EXPECT_EQ(back.runs[5].folder, p.runs[5].folder);
  EXPECT_EQ(back.conditions[4].values, p.conditions[4].values);

  std::ofstream(file) << "{\"scenario\": \"x\"}";
  EXPECT_NE(input_error_of([&] { ex::read_sweep_json(file); }).find("'scenario_file': missing"), std::string::npos);
  std::ofstream(file) << "{\"scenario\": [1,";
  EXPECT_NE(input_error_of([&] { ex::read_sweep_json(file); }).find("sweep.json"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Plan, SlurmScriptRunsShardKInTaskK) {
  const ex::SweepPlan p = two_by_three();
  ex::SlurmOptions o;
  o.dsmcl = "/opt/dsmcl bin/dsmcl";
  o.work_dir = "/home/me";
  o.out_dir = "runs/sweep";
  o.tasks = 4;
  o.jobs_per_task = 2;
  o.sbatch_lines = {"--time=01:00:00"};
  const std::string s = ex::slurm_script(p, o);
  EXPECT_NE(s.find("#SBATCH --array=0-3\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --output=/home/me/runs/sweep/logs/slurm-%A_%a.out\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --time=01:00:00\n"), std::string::npos);
  EXPECT_NE(s.find("cd '/home/me'\n"), std::string::npos);
  EXPECT_NE(s.find("exec '/opt/dsmcl bin/dsmcl' sweep 's.yaml' --seeds 7,8 --set 'duration=5' --vary 'a.x=1,2' "
                   "--vary 'b=p,q,r' --jobs 2 --shard \"${SLURM_ARRAY_TASK_ID}/4\" --out 'runs/sweep'\n"),
            std::string::npos)
      << s;
}

TEST(Plan, ShellQuote) {
  EXPECT_EQ(ex::shell_quote("a b"), "'a b'");
  EXPECT_EQ(ex::shell_quote("it's"), "'it'\\''s'");
}

}  // namespace
