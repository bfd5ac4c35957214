#pragma once
// A shipped scenario (scenarios/<name>.yaml) run quietly into `dir`/run,
// snapshots off (only the figures), for the tests that count seeds.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace scenarios {

inline RunResult run_shipped(const std::string& name, std::optional<std::uint64_t> seed,
                             std::vector<std::string> overrides, const std::filesystem::path& dir) {
  LoadOptions lo;
  lo.seed = seed;
  lo.overrides = std::move(overrides);
  lo.overrides.insert(lo.overrides.begin(), "outputs.snapshot_times=[]");
  const Scenario s = load_scenario(std::string(DSMCL_SOURCE_DIR) + "/scenarios/" + name + ".yaml", lo);
  RunOptions ro;
  ro.out_dir = (dir / "run").string();
  ro.overwrite = true;
  ro.progress = false;
  return run_scenario(s, ro);
}

}  // namespace scenarios
