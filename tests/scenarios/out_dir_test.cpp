#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scenarios/runner.h"
#include "scratch_dir.h"
#include "world/input_error.h"

namespace fs = std::filesystem;

namespace {

scenarios::RunOptions options_for(const fs::path& dir, bool overwrite) {
  scenarios::RunOptions o;
  o.out_dir = dir.string();
  o.overwrite = overwrite;
  return o;
}

}  // namespace

// The same refusals as a run makes, before any work, and nothing is touched.
TEST(CheckOutDir, RefusesWhatARunWouldRefuseAndTouchesNothing) {
  const fs::path root = testing_util::scratch_dir("out_dir_test");
  fs::remove_all(root);
  fs::create_directories(root);
  EXPECT_THROW(scenarios::check_out_dir(options_for("", false)), world::InputError);
  EXPECT_NO_THROW(scenarios::check_out_dir(options_for(root / "new", false)));
  EXPECT_FALSE(fs::exists(root / "new"));

  const fs::path run = root / "run";
  fs::create_directories(run);
  std::ofstream(run / "summary.json") << "{}";
  try {
    scenarios::check_out_dir(options_for(run, false));
    FAIL() << "an existing run folder without --overwrite";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.file(), run.string());
    EXPECT_NE(e.expected().find("--overwrite"), std::string::npos);
  }
  EXPECT_NO_THROW(scenarios::check_out_dir(options_for(run, true)));
  EXPECT_TRUE(fs::exists(run / "summary.json"));  // checked, not removed

  const fs::path other = root / "other";
  fs::create_directories(other);
  std::ofstream(other / "notes.txt") << "mine";
  EXPECT_THROW(scenarios::check_out_dir(options_for(other, true)), world::InputError);  // not a run folder
  EXPECT_TRUE(fs::exists(other / "notes.txt"));
}
