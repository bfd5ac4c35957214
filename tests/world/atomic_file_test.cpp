#include "world/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include "scratch_dir.h"

namespace fs = std::filesystem;

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporary) {
  const fs::path dir = testing_util::scratch_dir("atomic");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "a.txt").string();
  world::write_file_atomically(path, "first");
  world::write_file_atomically(path, "second");
  std::stringstream ss;
  ss << std::ifstream(path).rdbuf();
  EXPECT_EQ(ss.str(), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(AtomicFile, FailureNamesThePath) {
  try {
    world::write_file_atomically("/nonexistent_dir/x.txt", "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/x.txt"), std::string::npos);
  }
  EXPECT_THROW(world::write_image_atomically("/tmp/x.unknownext", cv::Mat(2, 2, CV_8UC3)), std::runtime_error);
}
