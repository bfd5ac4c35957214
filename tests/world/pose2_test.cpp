#include "world/pose2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "matchers.h"

using testing_util::PoseNear;
using world::Pose2;

TEST(NormalizeAngle, WrapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(world::normalize_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(world::normalize_angle(M_PI), -M_PI);
  EXPECT_DOUBLE_EQ(world::normalize_angle(-M_PI), -M_PI);
  EXPECT_NEAR(world::normalize_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(world::normalize_angle(-5 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(world::normalize_angle(1000.0), std::remainder(1000.0, 2 * M_PI), 1e-9);
}

TEST(AngleDifference, TakesTheShortWayRound) {
  EXPECT_NEAR(world::angle_difference(M_PI - 0.1, -M_PI + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(world::angle_difference(0.1, -0.1), 0.2, 1e-12);
}

TEST(Pose2, ComposeByHand) {
  // At (1, 2) facing +y; one metre ahead is (1, 3).
  const Pose2 a(1, 2, M_PI / 2);
  EXPECT_THAT(a * Pose2(1, 0, 0), PoseNear(Pose2(1, 3, M_PI / 2), 1e-12));
  EXPECT_THAT(a * Pose2(0, 1, M_PI / 2), PoseNear(Pose2(0, 2, M_PI), 1e-12));
}

TEST(Pose2, TransformPointByHand) {
  const Pose2 a(1, 2, M_PI / 2);
  const Eigen::Vector2d p = a.transform_point({2, 0});
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 4.0, 1e-12);
  const Eigen::Vector2d back = a.inverse_transform_point(p);
  EXPECT_NEAR(back.x(), 2.0, 1e-12);
  EXPECT_NEAR(back.y(), 0.0, 1e-12);
}

class Pose2Properties : public ::testing::Test {
 protected:
  Pose2 random_pose() { return Pose2(u(rng) * 10, u(rng) * 10, u(rng) * 4); }
  std::mt19937_64 rng{42};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
};

TEST_F(Pose2Properties, ComposeWithInverseIsIdentity) {
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = random_pose();
    EXPECT_THAT(a * a.inverse(), PoseNear(Pose2(), 1e-9));
    EXPECT_THAT(a.inverse() * a, PoseNear(Pose2(), 1e-9));
  }
}

TEST_F(Pose2Properties, Associative) {
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = random_pose(), b = random_pose(), c = random_pose();
    EXPECT_THAT((a * b) * c, PoseNear(a * (b * c), 1e-9));
  }
}

TEST_F(Pose2Properties, IdentityIsNeutral) {
  for (int i = 0; i < 100; ++i) {
    const Pose2 a = random_pose();
    EXPECT_THAT(a * Pose2(), PoseNear(a, 1e-12));
    EXPECT_THAT(Pose2() * a, PoseNear(a, 1e-12));
  }
}

TEST_F(Pose2Properties, BetweenRecoversTheMotion) {
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = random_pose(), b = random_pose();
    EXPECT_THAT(a * a.between(b), PoseNear(b, 1e-9));
  }
}

TEST_F(Pose2Properties, TransformPointMatchesCompose) {
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = random_pose();
    const Eigen::Vector2d p(u(rng) * 5, u(rng) * 5);
    const Pose2 composed = a * Pose2(p.x(), p.y(), 0);
    const Eigen::Vector2d q = a.transform_point(p);
    EXPECT_NEAR(q.x(), composed.x, 1e-9);
    EXPECT_NEAR(q.y(), composed.y, 1e-9);
    const Eigen::Vector2d r = a.inverse_transform_point(q);
    EXPECT_NEAR(r.x(), p.x(), 1e-9);
    EXPECT_NEAR(r.y(), p.y(), 1e-9);
  }
}

TEST_F(Pose2Properties, ThetaStaysNormalised) {
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = random_pose() * random_pose() * random_pose();
    EXPECT_GE(a.theta, -M_PI);
    EXPECT_LT(a.theta, M_PI);
  }
}
