#pragma once
// The message of the world::InputError that `f` throws, or "(no error)":
// for tests that check what a bad input is told.

#include <functional>
#include <string>

#include "world/input_error.h"

namespace testing_util {

inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const world::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace testing_util
