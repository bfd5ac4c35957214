#include "localization/motion/odometry_history.h"

#include <gtest/gtest.h>

#include <cmath>

#include "matchers.h"

namespace localization {
namespace {

using testing_util::PoseNear;

TEST(OdometryHistory, InterpolatesBetweenTheReadingsAroundTheStamp) {
  OdometryHistory h(5.0);
  h.add({1.0, world::Pose2(0, 0, 0)});
  h.add({1.1, world::Pose2(0.03, 0.01, 0.1)});
  EXPECT_THAT(*h.at(1.0), PoseNear(world::Pose2(0, 0, 0), 1e-12));
  EXPECT_THAT(*h.at(1.075), PoseNear(world::Pose2(0.0225, 0.0075, 0.075), 1e-12));
  EXPECT_THAT(*h.at(1.1), PoseNear(world::Pose2(0.03, 0.01, 0.1), 1e-12));
}

TEST(OdometryHistory, HeadingTakesTheShorterArcAcrossPi) {
  OdometryHistory h(5.0);
  h.add({0.0, world::Pose2(0, 0, M_PI - 0.1)});
  h.add({1.0, world::Pose2(0, 0, -M_PI + 0.1)});
  EXPECT_NEAR(std::abs(h.at(0.5)->theta), M_PI, 1e-12);  // through pi, not through 0
}

TEST(OdometryHistory, NoExtrapolationAndNothingBeforeTheOldest) {
  OdometryHistory h(5.0);
  EXPECT_FALSE(h.at(0.0).has_value());
  h.add({2.0, world::Pose2(1, 0, 0)});
  h.add({3.0, world::Pose2(2, 0, 0)});
  EXPECT_FALSE(h.at(1.99).has_value());
  EXPECT_THAT(*h.at(10.0), PoseNear(world::Pose2(2, 0, 0), 1e-12));
}

TEST(OdometryHistory, KeepsTheSpanAndRestartsWhenTimeGoesBack) {
  OdometryHistory h(1.0);
  for (int k = 0; k <= 100; ++k) h.add({0.1 * k, world::Pose2(0.1 * k, 0, 0)});
  // Readings from 9.0 s (10 s minus the span) on, plus the one before.
  EXPECT_LE(h.oldest_stamp(), 9.0);
  EXPECT_GT(h.oldest_stamp(), 8.85);
  EXPECT_THAT(*h.at(9.0), PoseNear(world::Pose2(9.0, 0, 0), 1e-9));
  EXPECT_FALSE(h.at(8.0).has_value());
  h.add({0.5, world::Pose2(5, 5, 0)});  // a log played again
  EXPECT_EQ(h.size(), 1u);
  EXPECT_THAT(*h.at(0.7), PoseNear(world::Pose2(5, 5, 0), 1e-12));
}

}  // namespace
}  // namespace localization
