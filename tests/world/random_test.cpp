#include "world/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

TEST(Random, UniformAndNormalMoments) {
  std::mt19937_64 rng(7);
  const int n = 100000;
  double su = 0, sn = 0, sn2 = 0;
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = world::uniform01(rng);
    lo = std::min(lo, u), hi = std::max(hi, u);
    su += u;
    const double z = world::standard_normal(rng);
    sn += z, sn2 += z * z;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Standard errors: uniform mean 0.29/sqrt(n) = 0.0009, normal mean 0.0032, variance 0.0045.
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.015);
  EXPECT_NEAR(sn2 / n - (sn / n) * (sn / n), 1.0, 0.02);
}

TEST(Random, NormalTailsHaveTheirMass) {
  // P(|z| > 2) = 0.0455; standard error over 100 000 draws 0.00066.
  std::mt19937_64 rng(11);
  int beyond = 0;
  for (int i = 0; i < 100000; ++i) beyond += std::abs(world::standard_normal(rng)) > 2.0;
  EXPECT_NEAR(beyond / 100000.0, 0.0455, 0.003);
}

TEST(Random, UniformIndexCoversTheRangeEvenly) {
  std::mt19937_64 rng(3);
  std::vector<int> hits(7, 0);
  for (int i = 0; i < 70000; ++i) ++hits.at(world::uniform_index(rng, 7));
  for (int h : hits) EXPECT_NEAR(h, 10000, 400);  // sd 93
  EXPECT_EQ(world::uniform_index(rng, 1), 0u);
  EXPECT_THROW(world::uniform_index(rng, 0), std::invalid_argument);
}

TEST(Random, SameNumbersOnEveryStandardLibrary) {
  // Pinned: mt19937_64's output is fixed by the standard and the samplers
  // are written out, so these hold with any compiler and library.
  std::mt19937_64 rng(42);
  const double u = world::uniform01(rng);
  const double z = world::standard_normal(rng);
  const std::size_t k = world::uniform_index(rng, 1000);
  EXPECT_EQ(u, 0x1.82a3befaddcbcp-1);  // 0.755155532954539
  EXPECT_NEAR(z, 0x1.6f501e1f0411cp-1, 1e-15);  // 0.717408124242897 (std::log may differ in the last bit)
  EXPECT_EQ(k, 136u);
}

}  // namespace
