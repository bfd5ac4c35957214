// The fuzz targets in the normal suite: each runs on every file of its
// committed seed corpus (corpus/<target>/) and of its regressions
// (regressions/<target>/: inputs a fuzzing run found to crash, kept after
// the fix). A target returns for a result or a world::InputError; any other
// exception fails the test here, a crash fails the whole binary, and under
// DSMCL_SANITIZE the sanitizers check each input as the fuzzer's build does.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

int fuzz_scenario(const std::uint8_t* data, std::size_t size);
int fuzz_map(const std::uint8_t* data, std::size_t size);
int fuzz_carmen(const std::uint8_t* data, std::size_t size);
int fuzz_bag(const std::uint8_t* data, std::size_t size);
int fuzz_mcap(const std::uint8_t* data, std::size_t size);
int fuzz_cdr(const std::uint8_t* data, std::size_t size);
int fuzz_image(const std::uint8_t* data, std::size_t size);
int fuzz_run_folder(const std::uint8_t* data, std::size_t size);
int fuzz_pairs(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;
const fs::path kFuzzDir = fs::path(DSMCL_SOURCE_DIR) / "tests" / "fuzz";

std::vector<fs::path> inputs(const std::string& target, const std::string& folder) {
  std::vector<fs::path> out;
  const fs::path dir = kFuzzDir / folder / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void run_all(const std::string& target, const std::function<int(const std::uint8_t*, std::size_t)>& fn,
             std::size_t min_seeds) {
  const std::vector<fs::path> seeds = inputs(target, "corpus");
  EXPECT_GE(seeds.size(), min_seeds) << "the committed corpus of " << target << " is missing";
  std::vector<fs::path> all = seeds;
  const std::vector<fs::path> regressions = inputs(target, "regressions");
  all.insert(all.end(), regressions.begin(), regressions.end());
  for (const fs::path& p : all) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    SCOPED_TRACE(p.string());
    EXPECT_NO_THROW(fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  }
}

TEST(FuzzCorpus, Scenario) { run_all("scenario", fuzz_scenario, 4); }
TEST(FuzzCorpus, Map) { run_all("map", fuzz_map, 3); }
TEST(FuzzCorpus, Carmen) { run_all("carmen", fuzz_carmen, 3); }
TEST(FuzzCorpus, Bag) { run_all("bag", fuzz_bag, 3); }
TEST(FuzzCorpus, Mcap) { run_all("mcap", fuzz_mcap, 3); }
TEST(FuzzCorpus, Cdr) { run_all("cdr", fuzz_cdr, 5); }
TEST(FuzzCorpus, Image) { run_all("image", fuzz_image, 5); }
TEST(FuzzCorpus, RunFolder) { run_all("run_folder", fuzz_run_folder, 4); }
TEST(FuzzCorpus, Pairs) { run_all("pairs", fuzz_pairs, 3); }

}  // namespace
