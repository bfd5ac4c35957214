#include "sim/obstacle_path.h"

#include <gtest/gtest.h>

TEST(ObstaclePath, PingPongWalksThereAndBack) {
  const sim::ObstaclePath p({{0, 0}, {4, 0}}, sim::ObstacleConfig::Mode::kPingPong);
  EXPECT_DOUBLE_EQ(p.cycle_length(), 8.0);
  EXPECT_DOUBLE_EQ(p.position_at(1.0).x(), 1.0);
  EXPECT_DOUBLE_EQ(p.position_at(5.0).x(), 3.0);  // on the way back
  EXPECT_DOUBLE_EQ(p.position_at(8.0).x(), 0.0);
  EXPECT_DOUBLE_EQ(p.position_at(9.5).x(), 1.5);  // second cycle
}

TEST(ObstaclePath, LoopClosesBackToTheFirstWaypoint) {
  const sim::ObstaclePath p({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, sim::ObstacleConfig::Mode::kLoop);
  EXPECT_DOUBLE_EQ(p.cycle_length(), 8.0);
  EXPECT_DOUBLE_EQ(p.position_at(3.0).y(), 1.0);
  EXPECT_DOUBLE_EQ(p.position_at(7.0).x(), 0.0);
  EXPECT_DOUBLE_EQ(p.position_at(7.0).y(), 1.0);  // on the closing edge
}
