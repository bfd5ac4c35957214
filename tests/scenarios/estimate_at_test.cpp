// estimate_at: the localizer's estimate moved back to a camera pixel's
// capture stamp by the odometry since (issue 27, item 8).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "matchers.h"
#include "scenarios/estimate_at.h"
#include "world/occupancy_grid.h"

namespace scenarios {
namespace {

using testing_util::PoseNear;

// A free 5 m x 5 m room, and a filter whose particles all sit at `start`
// (a zero covariance: the estimate is that pose exactly).
localization::Mcl filter_at(const world::Pose2& start) {
  localization::MclConfig c;
  c.kld.enabled = false;
  c.min_particles = c.max_particles = 100;
  auto grid = std::make_shared<const world::OccupancyGrid>(50, 50, 0.1, Eigen::Vector2d(0, 0));
  localization::Mcl mcl(c, grid, 1);
  mcl.initialize_gaussian(start, Eigen::Matrix3d::Zero());
  return mcl;
}

TEST(EstimateAt, MovesTheEstimateBackByTheOdometrySinceTheStamp) {
  // The robot faces +y in the world; its odometry's x is forward: 0.5 m/s,
  // readings every 0.1 s from t = 1.0.
  localization::Mcl mcl = filter_at({1.0, 2.0, M_PI / 2});
  for (int k = 0; k <= 2; ++k) mcl.on_odometry({1.0 + 0.1 * k, world::Pose2(0.05 * k, 0.0, 0.0)});
  const localization::Estimate now = mcl.estimate();
  EXPECT_THAT(now.pose, PoseNear(world::Pose2(1.0, 2.1, M_PI / 2), 1e-9));
  // Captured at 1.15 s: odometry 0.075 m, 0.025 m before the newest reading.
  const auto then = estimate_at(mcl, 1.15);
  ASSERT_TRUE(then);
  EXPECT_THAT(then->pose, PoseNear(world::Pose2(1.0, 2.075, M_PI / 2), 1e-9));
  ASSERT_EQ(then->clusters.size(), 1u);
  EXPECT_THAT(then->clusters.front().mean, PoseNear(then->pose, 0.0));
  // The same belief: its spread is the estimate's (the confidence test's).
  EXPECT_EQ(then->covariance, now.covariance);
  // At a reading's stamp: that reading's pose.
  EXPECT_THAT(estimate_at(mcl, 1.0)->pose, PoseNear(world::Pose2(1.0, 2.0, M_PI / 2), 1e-9));
}

TEST(EstimateAt, FollowsATurnInTheRobotsFrame) {
  // Forward 0.1 m while turning a quarter left over 0.2 s; half way (the
  // odometry interpolated: 0.05 m, pi/4) from the estimate of now,
  // (1.1, 2, pi/2), is (1.05, 2, pi/4): where the start moved by half the
  // odometry would be.
  localization::Mcl mcl = filter_at({1.0, 2.0, 0.0});
  mcl.on_odometry({0.0, world::Pose2(0.0, 0.0, 0.0)});
  mcl.on_odometry({0.2, world::Pose2(0.1, 0.0, M_PI / 2)});
  EXPECT_THAT(mcl.estimate().pose, PoseNear(world::Pose2(1.1, 2.0, M_PI / 2), 1e-9));
  EXPECT_THAT(estimate_at(mcl, 0.1)->pose, PoseNear(world::Pose2(1.05, 2.0, M_PI / 4), 1e-9));
}

TEST(EstimateAt, TheEstimateAsItIsAtOrAfterTheNewestReadingAndWithoutOdometry) {
  localization::Mcl mcl = filter_at({1.0, 2.0, M_PI / 2});
  const auto before_odometry = estimate_at(mcl, 3.0);  // no odometry: poses are as now
  ASSERT_TRUE(before_odometry);
  EXPECT_THAT(before_odometry->pose, PoseNear(mcl.estimate().pose, 0.0));
  for (int k = 0; k <= 2; ++k) mcl.on_odometry({1.0 + 0.1 * k, world::Pose2(0.05 * k, 0.0, 0.0)});
  // At the newest reading, or later (a pixel before the next reading): the
  // same bits as estimate(); no extrapolation.
  for (double stamp : {1.2, 1.25}) {
    const auto e = estimate_at(mcl, stamp);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->pose.x, mcl.estimate().pose.x);
    EXPECT_EQ(e->pose.y, mcl.estimate().pose.y);
    EXPECT_EQ(e->pose.theta, mcl.estimate().pose.theta);
  }
}

TEST(EstimateAt, NothingBeforeTheOdometryTheFilterKeeps) {
  localization::Mcl mcl = filter_at({1.0, 2.0, 0.0});
  for (int k = 0; k <= 100; ++k) mcl.on_odometry({0.1 * k, world::Pose2(0.01 * k, 0.0, 0.0)});  // 0 .. 10 s
  EXPECT_FALSE(estimate_at(mcl, 10.0 - localization::Mcl::kOdometryHistorySeconds - 0.5));
  EXPECT_TRUE(estimate_at(mcl, 9.0));
}

}  // namespace
}  // namespace scenarios
