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

