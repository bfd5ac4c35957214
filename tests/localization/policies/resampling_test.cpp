#include "localization/policies/resampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <tuple>

#include "localization/policies/kld.h"

namespace localization {
namespace {

TEST(LowVariance, CountsAreFloorOrCeilOfWeightTimesCount) {
  const std::vector<double> w{0.5, 0.25, 0.15, 0.1};
  for (double offset : {0.3, 0.999}) {
    const std::vector<std::size_t> d = low_variance_indices(w, 20, offset);
    ASSERT_EQ(d.size(), 20u);
    std::vector<int> count(4, 0);
    for (std::size_t i : d) ++count[i];
    // 0.5*20 = 10, 0.25*20 = 5, 0.15*20 = 3, 0.1*20 = 2: exact multiples.
    EXPECT_EQ(count[0], 10);
    EXPECT_EQ(count[1], 5);
    EXPECT_EQ(count[2], 3);
    EXPECT_EQ(count[3], 2);
  }
}

TEST(LowVariance, FractionalShares) {
  // 1/3 each over 4 draws: every particle twice at most, once at least.
  const std::vector<std::size_t> d = low_variance_indices({1.0, 1.0, 1.0}, 4, 0.5);
  std::vector<int> count(3, 0);
  for (std::size_t i : d) ++count[i];
  for (int c : count) {
    EXPECT_GE(c, 1);
    EXPECT_LE(c, 2);
  }
  EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
}

TEST(LowVariance, ZeroWeightsNeverDrawn) {
  const std::vector<std::size_t> d = low_variance_indices({0.0, 1.0, 0.0}, 7, 0.0);
  for (std::size_t i : d) EXPECT_EQ(i, 1u);
}

// The textbook loop (Table 4.4, as the filter ran it until the branch-free
// merge): the same indices for any weights, zeros and ties included.
std::vector<std::size_t> textbook_indices(const std::vector<double>& weights, std::size_t count, double offset) {
  std::vector<std::size_t> drawn;
  double total = 0.0;
  for (double w : weights) total += w;
  const double step = total / static_cast<double>(count);
  double pointer = offset * step;
  double cumulative = weights[0];
  std::size_t i = 0;
  for (std::size_t m = 0; m < count; ++m) {
    while (pointer >= cumulative && i + 1 < weights.size()) cumulative += weights[++i];
    drawn.push_back(i);
    pointer += step;
  }
  return drawn;
}

TEST(LowVariance, TheTextbookLoopsIndices) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> w(1 + trial % 97);
    for (double& x : w) x = trial % 3 == 0 && u(rng) < 0.4 ? 0.0 : std::exp(-20.0 * u(rng));
    if (trial % 5 == 0) w.back() = 0.0;
    if (std::all_of(w.begin(), w.end(), [](double x) { return x == 0.0; })) w.front() = 1.0;
    const std::size_t count = 1 + static_cast<std::size_t>(trial * 7 % 150);
    const double offset = trial == 0 ? 0.0 : u(rng);
    ASSERT_EQ(low_variance_indices(w, count, offset), textbook_indices(w, count, offset)) << "trial " << trial;
  }
}

// Filter-sized sets: thousands of particles, weights from tracked (a few
// carry most) to flat, counts above and below the size, offsets at 0 and
// near 1; and weights the fast search does not take (negative, inf).
TEST(LowVariance, TheTextbookLoopsIndicesOnFilterSizedSets) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<double> w(1 + static_cast<std::size_t>(u(rng) * 6000.0));
    const double spread = trial % 4 == 0 ? 0.0 : trial % 4 == 1 ? 2.0 : 40.0;
    for (double& x : w) x = trial % 7 == 0 && u(rng) < 0.3 ? 0.0 : std::exp(-spread * u(rng));
    if (trial % 11 == 0) w.assign(w.size(), 1.0 / static_cast<double>(w.size()));  // just resampled: all equal
    if (std::all_of(w.begin(), w.end(), [](double x) { return x == 0.0; })) w.front() = 1.0;
    const std::size_t count = trial % 3 == 0 ? w.size() : 1 + static_cast<std::size_t>(u(rng) * 8000.0);
    const double offset = trial % 13 == 0 ? 0.0 : trial % 13 == 1 ? std::nextafter(1.0, 0.0) : u(rng);
    ASSERT_EQ(low_variance_indices(w, count, offset), textbook_indices(w, count, offset)) << "trial " << trial;
  }
  for (double odd : {-0.25, HUGE_VAL}) {
    std::vector<double> w{0.5, odd, 0.25, 1.0};
    EXPECT_EQ(low_variance_indices(w, 9, 0.4), textbook_indices(w, 9, 0.4)) << odd;
  }
}

TEST(SelectiveResampling, BelowTheFractionOnly) {
  EXPECT_TRUE(needs_resampling(40.0, 100, 0.5));
  EXPECT_FALSE(needs_resampling(60.0, 100, 0.5));
}

TEST(Kld, BoundByHand) {
  // k = 2: (1 / 0.1) * (1 - 2/9 + sqrt(2/9) * 2.33)^3 = 66.039...
  EXPECT_NEAR(kld_sample_bound(2, 0.05, 2.33), 66.0394, 1e-3);
  // k = 11: (10 / 0.1) * (1 - 2/90 + sqrt(2/90) * 2.33)^3 = 232.68...
  EXPECT_NEAR(kld_sample_bound(11, 0.05, 2.33), 232.680, 1e-3);
  EXPECT_EQ(kld_sample_bound(1, 0.05, 2.33), 1.0);
}

TEST(Kld, BinCounterCountsDistinctBins) {
  BinCounter b(0.5, 0.1);
  b.add(0.1, 0.1, 0.01);
  b.add(0.4, 0.2, 0.05);   // same bin
  b.add(0.6, 0.1, 0.01);   // next x bin
  b.add(-0.1, 0.1, 0.01);  // negative x bin
  b.add(0.1, 0.1, -0.05);  // negative theta bin
  EXPECT_EQ(b.count(), 4u);
  b.clear();
  EXPECT_EQ(b.count(), 0u);
}

// The bins are std::floor's, on both sides of zero and on the edges.
TEST(Kld, BinCounterBinsAreFloorsOnBothSidesAndOnTheEdges) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int round = 0; round < 200; ++round) {
    BinCounter b(0.5, 0.25);
    std::set<std::tuple<long, long, long>> plain;
    for (int i = 0; i < 300; ++i) {
      // Every third value a whole number of bins, -0 among them.
      const bool edge = i % 3 == 0;
      const double x = edge ? 0.5 * std::round(6.0 * u(rng)) : 3.0 * u(rng);
      const double y = i % 7 == 0 ? -0.0 : 3.0 * u(rng);
      const double t = edge ? 0.25 * std::round(12.0 * u(rng)) : M_PI * u(rng);
      b.add(x, y, t);
      plain.insert({static_cast<long>(std::floor(x * 2.0)), static_cast<long>(std::floor(y * 2.0)),
                    static_cast<long>(std::floor(t * 4.0))});
    }
    ASSERT_EQ(b.count(), plain.size()) << "round " << round;
  }
}

}  // namespace
}  // namespace localization
