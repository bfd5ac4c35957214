#pragma once
// Temporary files for the log tests: each test writes its handmade log into
// its own folder under the system temp dir, removed at the end.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace logs_test {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("dsmcl_logs_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `contents` to <dir>/<name> byte for byte; returns the path.
  std::string write(const std::string& name, const std::string& contents) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << contents;
    return p;
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string shared_data(const std::string& relative) { return std::string(DSMCL_SHARED_DIR) + "/data/real/" + relative; }

}  // namespace logs_test
