#pragma once
// Reusable matchers for geometry tests (STYLE.md: manif / Sophus).

#include <gmock/gmock.h>

#include <cmath>

#include "world/pose2.h"

namespace testing_util {

MATCHER_P2(PoseNear, expected, tolerance, "") {
  const double dth = std::abs(world::angle_difference(arg.theta, expected.theta));
  const bool ok = std::abs(arg.x - expected.x) <= tolerance && std::abs(arg.y - expected.y) <= tolerance &&
                  dth <= tolerance;
  *result_listener << "Actual: (" << arg.x << ", " << arg.y << ", " << arg.theta << ")";
  return ok;
}

}  // namespace testing_util
