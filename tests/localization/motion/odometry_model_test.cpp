#include "localization/motion/odometry_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace localization {
namespace {

TEST(OdometryDecompose, TurnTravelTurnByHand) {
  // From the origin facing +x to (1, 1) facing +y: turn 45 deg, travel
  // sqrt(2), turn another 45 deg.
  const OdometryDelta d = OdometryMotionModel::decompose({0, 0, 0}, {1, 1, M_PI / 2});
  EXPECT_NEAR(d.rotation1, M_PI / 4, 1e-12);
  EXPECT_NEAR(d.translation, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.rotation2, M_PI / 4, 1e-12);
}

TEST(OdometryDecompose, TurnOnTheSpotGoesToSecondRotation) {
  const OdometryDelta d = OdometryMotionModel::decompose({2, 3, 0.5}, {2.001, 3, 1.0});
  EXPECT_EQ(d.rotation1, 0.0);
  EXPECT_NEAR(d.rotation2, 0.5, 1e-12);
}

TEST(OdometryModel, NoiselessMotionIsExact) {
  const OdometryMotion m =
      OdometryMotionModel(OdometryMotionParams{0, 0, 0, 0})(OdometryMotionModel::decompose({0, 0, 0}, {1, 1, M_PI / 2}));
  world::Mt19937_64 rng(1);
  double x = 5, y = 5, theta = M_PI / 2;  // the same motion, turned by 90 deg
  m.sample(x, y, theta, rng);
  EXPECT_NEAR(x, 4.0, 1e-12);
  EXPECT_NEAR(y, 6.0, 1e-12);
  EXPECT_NEAR(theta, -M_PI, 1e-12);  // pi wraps to -pi
}

// The array form (the filter's) moves every particle as one call per
// particle would, bit for bit, across its chunks and their tail.
TEST(OdometryModel, ArraySampleIsOneCallPerParticle) {
  const OdometryMotion m = OdometryMotionModel(OdometryMotionParams{0.2, 0.05, 0.04, 0.02})(
      OdometryMotionModel::decompose({0, 0, 0.3}, {0.4, 0.1, 0.5}));
  const std::size_t n = 700;
  std::vector<double> x(n), y(n), theta(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 0.01 * i;
    y[i] = -0.02 * i;
    theta[i] = world::normalize_angle(0.05 * i);
  }
  std::vector<double> x1 = x, y1 = y, theta1 = theta;
  world::Mt19937_64 batch(9), single(9);
  m.sample(x.data(), y.data(), theta.data(), n, batch);
  for (std::size_t i = 0; i < n; ++i) {
    m.sample(x1[i], y1[i], theta1[i], single);
    ASSERT_EQ(std::memcmp(&x[i], &x1[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&y[i], &y1[i], sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&theta[i], &theta1[i], sizeof(double)), 0) << i;
  }
  EXPECT_EQ(batch(), single());  // the same draws
}

TEST(OdometryModel, BackwardsMotionUsesTheSmallTurnForNoise) {
  const OdometryMotion m =
      OdometryMotionModel(OdometryMotionParams{0.1, 0.0, 0.0, 0.0})(OdometryMotionModel::decompose({0, 0, 0}, {-1, 0, 0}));
  // rotation1 = pi, but the robot did not turn: no rotation noise.
  EXPECT_NEAR(m.rotation1_stddev(), 0.0, 1e-12);
}

// Moment test (STYLE.md): 100 000 samples of one motion; recover the noisy
// (rot1, trans, rot2) from each result and compare mean and standard
// deviation with PR Table 5.6's closed form.
TEST(OdometryModel, SampleMomentsMatchClosedForm) {
  const OdometryMotionParams p{0.2, 0.05, 0.04, 0.02};
  const OdometryDelta d{0.3, 0.5, -0.2};
  const OdometryMotion m = OdometryMotionModel(p)(d);
  const double sd_rot1 = std::sqrt(0.2 * 0.09 + 0.05 * 0.25);
  const double sd_trans = std::sqrt(0.04 * 0.25 + 0.02 * (0.09 + 0.04));
  const double sd_rot2 = std::sqrt(0.2 * 0.04 + 0.05 * 0.25);
  world::Mt19937_64 rng(42);
  const int n = 100000;
  double s[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    double x = 0, y = 0, theta = 0;
    m.sample(x, y, theta, rng);
    const double trans = std::hypot(x, y), rot1 = std::atan2(y, x), rot2 = world::angle_difference(theta, rot1);
    const double v[3] = {rot1, trans, rot2};
    for (int k = 0; k < 3; ++k) s[k] += v[k], s2[k] += v[k] * v[k];
  }
  const double expected_mean[3] = {0.3, 0.5, -0.2}, expected_sd[3] = {sd_rot1, sd_trans, sd_rot2};
  for (int k = 0; k < 3; ++k) {
    const double mean = s[k] / n, sd = std::sqrt(s2[k] / n - mean * mean);
    // Standard error of the mean: sd / sqrt(n) ~ 0.0005; of the sd ~ 0.0004.
    EXPECT_NEAR(mean, expected_mean[k], 0.003) << "component " << k;
    EXPECT_NEAR(sd, expected_sd[k], 0.003) << "component " << k;
  }
}

}  // namespace
}  // namespace localization
