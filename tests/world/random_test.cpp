#include "world/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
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

// The ziggurat against the closed form: moments to the fourth (a wrong
// layer or wedge shows in the kurtosis), and the CDF at points that fall in
// the fast path, the wedges and the tail beyond 3.654.
TEST(Random, ZigguratMomentsAreTheNormals) {
  std::mt19937_64 rng(7);
  const int n = 1000000;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = world::standard_normal_ziggurat(rng);
    s1 += z, s2 += z * z, s3 += z * z * z, s4 += z * z * z * z;
  }
  // Standard errors over 10^6: mean 0.001, E z^2 0.0014, E z^3 0.0039, E z^4 0.0096.
  EXPECT_NEAR(s1 / n, 0.0, 0.005);
  EXPECT_NEAR(s2 / n, 1.0, 0.007);
  EXPECT_NEAR(s3 / n, 0.0, 0.02);
  EXPECT_NEAR(s4 / n, 3.0, 0.05);
}

TEST(Random, ZigguratFollowsTheNormalCdf) {
  std::mt19937_64 rng(11);
  const int n = 1000000;
  const std::vector<double> at = {-3.8, -3.0, -2.0, -1.0, -0.3, 0.0, 0.2, 1.0, 2.5, 3.654, 4.0};
  std::vector<int> below(at.size(), 0);
  for (int i = 0; i < n; ++i) {
    const double z = world::standard_normal_ziggurat(rng);
    for (std::size_t k = 0; k < at.size(); ++k) below[k] += z < at[k];
  }
  for (std::size_t k = 0; k < at.size(); ++k) {
    const double p = 0.5 * std::erfc(-at[k] / std::sqrt(2.0));
    const double sd = std::sqrt(p * (1.0 - p) / n);
    EXPECT_NEAR(below[k] / static_cast<double>(n), p, 5.0 * sd + 1e-6) << "at " << at[k];
  }
}

TEST(Random, ZigguratReachesFarIntoTheTail) {
  // P(|z| > 4.5) = 6.8e-6: 27 expected in 4 million (sd 5.2).
  std::mt19937_64 rng(5);
  int beyond = 0;
  for (int i = 0; i < 4000000; ++i) beyond += std::abs(world::standard_normal_ziggurat(rng)) > 4.5;
  EXPECT_GT(beyond, 10);
  EXPECT_LT(beyond, 50);
}

TEST(Random, ZigguratGivesTheSameNumbersOnEveryStandardLibrary) {
  // Pinned like the polar method's: the tables come from std::exp and
  // std::log, so the last bit may differ outside glibc.
  std::mt19937_64 rng(42);
  const double expected[] = {0x1.63484f0f8dd2fp-1,    // 0.693911047600443
                             0x1.9e550f30f76ccp-1,    // 0.809242701270443
                             -0x1.16a15bb1abfaap+1};  // -2.176799260858350
  for (double e : expected) EXPECT_NEAR(world::standard_normal_ziggurat(rng), e, 1e-15);
}

}  // namespace

namespace {

// world::Mt19937_64 is std::mt19937_64 generated faster: the same numbers
// for any seed, across several twists, and after seeding again.
TEST(Random, FastMersenneTwisterGivesTheStandardsNumbers) {
  for (std::uint64_t seed : {std::uint64_t{5489}, std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{0xFFFFFFFFFFFFFFFF},
                             std::uint64_t{0x6F646F6D65747279}}) {
    std::mt19937_64 standard(seed);
    world::Mt19937_64 fast(seed);
    for (int i = 0; i < 5000; ++i) ASSERT_EQ(fast(), standard()) << "seed " << seed << ", number " << i;
    fast.seed(seed + 7);
    standard.seed(seed + 7);
    for (int i = 0; i < 700; ++i) ASSERT_EQ(fast(), standard()) << "seed " << seed + 7 << ", number " << i;
  }
  // The standard's own check: the 10000th number of the default seed.
  world::Mt19937_64 fresh;
  for (int i = 1; i < 10000; ++i) fresh();
  EXPECT_EQ(fresh(), 9981545732273789042ULL);
  // And the samplers draw the same from either engine.
  std::mt19937_64 a(3);
  world::Mt19937_64 b(3);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(world::standard_normal_ziggurat(a), world::standard_normal_ziggurat(b));
    ASSERT_EQ(world::standard_normal(a), world::standard_normal(b));
    ASSERT_EQ(world::uniform_index(a, 17), world::uniform_index(b, 17));
  }
}

}  // namespace

namespace {

// The batch form draws what as many single calls draw, tails included,
// and leaves the engine where they leave it.
TEST(Random, ZigguratBatchGivesTheSingleCallsNumbers) {
  world::Mt19937_64 single(11), batch(11);
  std::vector<double> out(100000);
  world::standard_normals_ziggurat(batch, out.data(), out.size());
  int tails = 0;
  for (double v : out) {
    ASSERT_EQ(v, world::standard_normal_ziggurat(single));
    tails += std::abs(v) > 3.6541528853610088;
  }
  EXPECT_GT(tails, 0);  // the slow path ran
  EXPECT_EQ(batch(), single());
}

}  // namespace

namespace {

// The seed derivation, against numbers computed by hand from the code it
// replaced (sim/src/seeding.cpp's derive_seed and the odometry faults' and
// the filter's own splitmix64): the same seeds bit for bit.
TEST(Random, Splitmix64MatchesTheReferenceAndTheOldCopies) {
  EXPECT_EQ(world::splitmix64(0), 0xE220A8397B1DCDAFULL);  // the reference generator's first output
  EXPECT_EQ(world::splitmix64(1), 0x910A2DEC89025CC1ULL);
  EXPECT_EQ(world::splitmix64(42), 0xBDD732262FEB6E95ULL);
  EXPECT_EQ(world::splitmix64(~0ULL), 0xE4D971771B652C20ULL);
  // The odometry faults' engine for seed 7 and the first fault kind.
  EXPECT_EQ(world::splitmix64(7 ^ world::splitmix64(0 + 1)), 0x7716DA39CBA275B2ULL);
}

TEST(Random, Fnv1aMatchesThePublishedTestVector) {
  EXPECT_EQ(world::fnv1a("a", 1), 0xaf63dc4c8601ec8cULL);  // Fowler, Noll, Vo reference suite
  EXPECT_EQ(world::fnv1a("", 0), world::kFnvOffsetBasis);
  // Continuing from a hash is hashing the concatenation.
  EXPECT_EQ(world::fnv1a("b", 1, world::fnv1a("a", 1)), world::fnv1a("ab", 2));
}

TEST(Random, DeriveSeedGivesTheOldSeedsBitForBit) {
  struct Case {
    std::uint64_t seed;
    const char* name;
    std::uint64_t expected;
  };
  const Case cases[] = {
      {0ULL, "", 0xC3817C016BA4FF30ULL},
      {0ULL, "laser", 0xAC0877812F1F8BADULL},
      {1ULL, "odometry", 0x1D506EC3B053F657ULL},
      {42ULL, "laser", 0x38A115C29044C5BBULL},
      {42ULL, "odometry", 0x579E434321124A4DULL},
      {42ULL, "camera:east", 0xA82FFE754A61EC05ULL},
      {42ULL, "odometry_faults", 0xD2D02DDF1588953AULL},
      {~0ULL, "camera:east", 0xF31C58508D74ECBAULL},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(world::derive_seed(c.seed, c.name), c.expected) << c.seed << " " << c.name;
    EXPECT_EQ(world::derive_seed(c.seed, c.name), world::splitmix64(c.seed ^ world::fnv1a(c.name, std::strlen(c.name))));
  }
}

}  // namespace
