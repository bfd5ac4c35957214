// The confidence rule: the position spread sqrt(var x + var y) against a
// bound, worked by hand.

#include "scenarios/confidence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace scenarios {
namespace {

localization::Estimate with_variances(double var_x, double var_y, double var_theta = 0.5) {
  localization::Estimate e;
  e.covariance.diagonal() << var_x, var_y, var_theta;
  e.covariance(0, 1) = e.covariance(1, 0) = 0.002;  // off-diagonal terms do not count
  return e;
}

TEST(Confidence, SpreadIsTheRootOfTheSummedPositionVariances) {
  EXPECT_DOUBLE_EQ(position_spread(with_variances(0.0009, 0.0016)), 0.05);  // 3 cm and 4 cm: 5 cm
  EXPECT_EQ(position_spread(with_variances(0.0, 0.0)), 0.0);
  EXPECT_TRUE(std::isnan(position_spread(with_variances(std::numeric_limits<double>::quiet_NaN(), 0.0))));
}

TEST(Confidence, AtMostTheBoundIsConfident) {
  EXPECT_EQ(kConfidentSpreadM, 0.1);
  EXPECT_EQ(kConvergedSpreadM, 0.3);
  EXPECT_TRUE(confident(with_variances(0.0036, 0.0064)));  // 0.1 m exactly: 0.06^2 + 0.08^2
  EXPECT_TRUE(confident(with_variances(0.0009, 0.0016)));
  EXPECT_FALSE(confident(with_variances(0.01, 0.0001)));   // 0.1005 m
  EXPECT_TRUE(confident(with_variances(0.01, 0.0001), 0.3));
  EXPECT_FALSE(confident(with_variances(std::numeric_limits<double>::quiet_NaN(), 0.0)));
  EXPECT_FALSE(confident(with_variances(INFINITY, 0.0), 1e300));
}

}  // namespace
}  // namespace scenarios
