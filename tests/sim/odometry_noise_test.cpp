#include "sim/odometry_noise.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

sim::EncoderNoiseConfig exact() {
  sim::EncoderNoiseConfig c;
  c.slip_sigma = 0.0;
  c.ticks_per_revolution = 0;
  return c;
}

// Both wheels roll `distance` in 1 cm steps.
void drive_straight(sim::EncoderOdometry& odo, double distance, std::mt19937_64& rng) {
  const int steps = static_cast<int>(std::lround(distance / 0.01));
  for (int i = 0; i < steps; ++i) odo.advance(0.01, 0.01, rng);
}

}  // namespace

TEST(EncoderOdometry, ScaleErrorOnBothWheelsStretchesDistance) {
  sim::EncoderNoiseConfig c = exact();
  c.left_scale_error = c.right_scale_error = 0.02;
  sim::EncoderOdometry odo(c, sim::RobotConfig{});
  std::mt19937_64 rng(1);
  drive_straight(odo, 2.0, rng);
  EXPECT_NEAR(odo.pose().x, 2.04, 1e-9);
  EXPECT_NEAR(odo.pose().theta, 0.0, 1e-12);
}

TEST(EncoderOdometry, UnequalWheelScalesBendAStraightLine) {
  sim::EncoderNoiseConfig c = exact();
  c.right_scale_error = 0.01;
  sim::EncoderOdometry odo(c, sim::RobotConfig{});
  std::mt19937_64 rng(1);
  drive_straight(odo, 1.0, rng);
  // The right wheel reads 1 cm more over 1 m: 0.01 / 0.33 rad of heading.
  EXPECT_NEAR(odo.pose().theta, 0.01 / 0.33, 1e-9);
}

TEST(EncoderOdometry, WheelBaseErrorScalesTurns) {
  sim::EncoderNoiseConfig c = exact();
  c.wheel_base_error = 0.1;
  sim::EncoderOdometry odo(c, sim::RobotConfig{});
  std::mt19937_64 rng(1);
  // Half a turn on the spot: each wheel rolls pi * 0.33 / 2 / 100 per step.
  const double d = M_PI * 0.33 / 2.0 / 100.0;
  for (int i = 0; i < 100; ++i) odo.advance(-d, d, rng);
  EXPECT_NEAR(odo.pose().theta, M_PI / 1.1, 1e-9);
}

TEST(EncoderOdometry, CountsWholeTicks) {
  sim::EncoderNoiseConfig c = exact();
  c.ticks_per_revolution = 100;  // one tick: 2 pi 0.0975 / 100 = 6.126 mm
  sim::EncoderOdometry odo(c, sim::RobotConfig{});
  std::mt19937_64 rng(1);
  for (int i = 0; i < 5; ++i) odo.advance(0.01, 0.01, rng);
  // 50 mm is 8.16 ticks: 8 counted.
  EXPECT_NEAR(odo.pose().x, 8 * 2.0 * M_PI * 0.0975 / 100.0, 1e-12);
}

TEST(EncoderOdometry, SlipDriftGrowsWithTheSquareRootOfDistance) {
  sim::EncoderNoiseConfig c = exact();
  c.slip_sigma = 0.02;
  const int runs = 2000;
  for (double distance : {1.0, 4.0}) {
    double sum2_x = 0, sum2_theta = 0;
    std::mt19937_64 rng(11);
    for (int r = 0; r < runs; ++r) {
      sim::EncoderOdometry odo(c, sim::RobotConfig{});
      drive_straight(odo, distance, rng);
      sum2_x += (odo.pose().x - distance) * (odo.pose().x - distance);
      sum2_theta += odo.pose().theta * odo.pose().theta;
    }
    // Per wheel variance slip^2 D; heading is the wheels' difference / b, sd slip sqrt(2 D) / b.
    const double sd_x = std::sqrt(sum2_x / runs), sd_theta = std::sqrt(sum2_theta / runs);
    // Forward is their mean, sd slip sqrt(D / 2); checked over 1 m only, since further on
    // the heading's own drift (x shrinks by about theta^2 / 2) adds to it.
    if (distance == 1.0) {
      EXPECT_NEAR(sd_x, 0.02 * std::sqrt(0.5), 0.06 * 0.02 * std::sqrt(0.5));
    }
    const double expected_theta = 0.02 * std::sqrt(2.0 * distance) / 0.33;
    EXPECT_NEAR(sd_theta, expected_theta, 0.06 * expected_theta) << distance;
  }
}

TEST(ThrunOdometryNoise, TranslationNoiseFromTranslation) {
  sim::ThrunOdometryNoiseConfig c{0.0, 0.0, 0.01, 0.0};  // alpha3 only: sd = 0.1 * translation
  const sim::ThrunOdometryNoise noise(c);
  std::mt19937_64 rng(3);
  const int n = 20000;
  for (double distance : {0.5, 2.0}) {
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      const world::Pose2 m = noise.perturb({distance, 0.0, 0.0}, rng);
      ASSERT_NEAR(m.y, 0.0, 1e-12);
      sum += m.x, sum2 += m.x * m.x;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, distance, 5 * 0.1 * distance / std::sqrt(n));
    EXPECT_NEAR(sd, 0.1 * distance, 0.03 * 0.1 * distance);
  }
}

TEST(ThrunOdometryNoise, TurnOnTheSpotHasNoFirstRotation) {
  sim::ThrunOdometryNoiseConfig c{0.01, 0.0, 0.0, 0.0};  // alpha1 only: sd = 0.1 * rotation
  const sim::ThrunOdometryNoise noise(c);
  std::mt19937_64 rng(4);
  const int n = 20000;
  double sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const world::Pose2 m = noise.perturb({0.0, 0.0, M_PI / 2}, rng);
    ASSERT_NEAR(m.x, 0.0, 1e-12);
    sum2 += (m.theta - M_PI / 2) * (m.theta - M_PI / 2);
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1 * M_PI / 2, 0.03 * 0.1 * M_PI / 2);
}

TEST(ThrunOdometryNoise, ZeroAlphasGiveTheTrueMotion) {
  const sim::ThrunOdometryNoise noise(sim::ThrunOdometryNoiseConfig{0, 0, 0, 0});
  std::mt19937_64 rng(1);
  const world::Pose2 m = noise.perturb({0.3, 0.1, 0.2}, rng);
  EXPECT_NEAR(m.x, 0.3, 1e-12);
  EXPECT_NEAR(m.y, 0.1, 1e-12);
  EXPECT_NEAR(m.theta, 0.2, 1e-12);
}
