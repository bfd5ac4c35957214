#include "sim/seeding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

TEST(Seeding, Fnv1aMatchesThePublishedTestVector) {
  // FNV-1a 64-bit of "a" (Fowler, Noll, Vo reference test suite).
  EXPECT_EQ(sim::fnv1a("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(sim::fnv1a("", 0), sim::kFnvOffsetBasis);
}

TEST(Seeding, DerivedSeedsDependOnSeedAndName) {
  EXPECT_EQ(sim::derive_seed(42, "laser"), sim::derive_seed(42, "laser"));
  EXPECT_NE(sim::derive_seed(42, "laser"), sim::derive_seed(42, "odometry"));
  EXPECT_NE(sim::derive_seed(42, "laser"), sim::derive_seed(43, "laser"));
}

TEST(Seeding, UniformAndNormalMoments) {
  std::mt19937_64 rng(7);
  const int n = 100000;
  double su = 0, sn = 0, sn2 = 0;
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = sim::uniform01(rng);
    lo = std::min(lo, u), hi = std::max(hi, u);
    su += u;
    const double z = sim::standard_normal(rng);
    sn += z, sn2 += z * z;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Standard errors: uniform mean 0.29/sqrt(n) = 0.0009, normal mean 0.0032, variance 0.0045.
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.015);
  EXPECT_NEAR(sn2 / n - (sn / n) * (sn / n), 1.0, 0.02);
}
