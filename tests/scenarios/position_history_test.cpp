// PositionHistory: the reference poses kept for a late camera's pixels.
#include <gtest/gtest.h>

#include "scenarios/position_history.h"

namespace scenarios {
namespace {

TEST(PositionHistory, InterpolatesBetweenThePositionsAroundTheStamp) {
  PositionHistory h(5.0);
  h.add(1.0, {1.0, 2.0});
  h.add(1.5, {2.0, 2.0});
  h.add(2.0, {2.0, 4.0});
  // A quarter of the way from 1.0 to 1.5, then half way from 1.5 to 2.0.
  EXPECT_NEAR(h.at(1.125)->x(), 1.25, 1e-12);
  EXPECT_NEAR(h.at(1.125)->y(), 2.0, 1e-12);
  EXPECT_NEAR(h.at(1.75)->x(), 2.0, 1e-12);
  EXPECT_NEAR(h.at(1.75)->y(), 3.0, 1e-12);
  // At a kept stamp: that position, bit for bit.
  EXPECT_EQ(*h.at(1.5), Eigen::Vector2d(2.0, 2.0));
  EXPECT_EQ(*h.at(2.0), Eigen::Vector2d(2.0, 4.0));
  EXPECT_EQ(h.newest_stamp(), 2.0);
}

TEST(PositionHistory, NothingOutsideWhatItKeeps) {
  PositionHistory h(5.0);
  EXPECT_FALSE(h.at(1.0));
  EXPECT_FALSE(h.newest_stamp());
  h.add(1.0, {1.0, 2.0});
  EXPECT_EQ(*h.at(1.0), Eigen::Vector2d(1.0, 2.0));
  h.add(2.0, {2.0, 4.0});
  EXPECT_FALSE(h.at(0.999));  // before the oldest
  EXPECT_FALSE(h.at(2.001));  // after the newest: no extrapolation
}

TEST(PositionHistory, KeepsTheSpanAndTheLatestOfEqualStamps) {
  PositionHistory h(1.0);
  for (int k = 0; k <= 30; ++k) h.add(0.1 * k, {0.1 * k, 0.0});  // 0 .. 3 s
  EXPECT_FALSE(h.at(1.85));              // more than the span before the newest (3.0)
  EXPECT_NEAR(h.at(2.05)->x(), 2.05, 1e-12);
  h.add(3.0, {5.0, 5.0});                // a second position at the newest stamp
  EXPECT_EQ(*h.at(3.0), Eigen::Vector2d(5.0, 5.0));
}

TEST(PositionHistory, RestartsWhenTimeGoesBack) {
  PositionHistory h(5.0);
  h.add(10.0, {1.0, 1.0});
  h.add(11.0, {2.0, 1.0});
  h.add(3.0, {7.0, 7.0});  // a log played again
  EXPECT_FALSE(h.at(10.5));
  EXPECT_EQ(*h.at(3.0), Eigen::Vector2d(7.0, 7.0));
  EXPECT_EQ(h.newest_stamp(), 3.0);
}

}  // namespace
}  // namespace scenarios
