#pragma once
// A scratch folder under the system temp folder, private to this test
// process: ctest runs the tests of one binary as parallel processes, and a
// fixed shared path let them overwrite each other's files (seen in CI).

#include <unistd.h>

#include <filesystem>
#include <string>

namespace testing_util {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("dsmcl_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace testing_util
