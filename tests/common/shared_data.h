#pragma once
// The shared real logs (../shared/data) are not in every clone: a test that
// needs one skips without it, except in CI (CI=true), where the data is
// there and a missing file means a broken path that must not pass
// silently (golden_runs.sh does the same).

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace testing_util {

inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::strcmp(ci, "true") == 0;
}

}  // namespace testing_util

// Skips the test (fails it in CI) when `path` does not exist. For test
// bodies and SetUp (functions returning void).
#define DSMCL_REQUIRE_SHARED_FILE(path)                                                      \
  do {                                                                                       \
    const std::string dsmcl_shared_path_ = (path);                                           \
    if (!std::filesystem::exists(dsmcl_shared_path_)) {                                      \
      if (testing_util::in_ci()) FAIL() << "CI=true and the shared data is missing: " << dsmcl_shared_path_; \
      GTEST_SKIP() << "shared data not present: " << dsmcl_shared_path_;                     \
    }                                                                                        \
  } while (0)
