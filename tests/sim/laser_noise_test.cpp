#include "sim/laser_noise.h"

#include <gtest/gtest.h>

#include <cmath>

using Component = sim::LaserNoiseModel::Component;

namespace {

struct Moments {
  int count = 0;
  double sum = 0, sum2 = 0;
  void add(double x) { ++count, sum += x, sum2 += x * x; }
  double mean() const { return sum / count; }
  double sd() const { return std::sqrt(sum2 / count - mean() * mean()); }
};

}  // namespace

TEST(LaserNoise, MixtureProportionsAndMomentsMatchTheParameters) {
  sim::LaserNoiseConfig c;
  c.hit_sigma = 0.05;
  c.short_probability = 0.1;
  c.short_lambda = 1.0;
  c.max_probability = 0.05;
  c.random_probability = 0.05;
  const sim::LaserNoiseModel model(c, 8.0);
  world::Mt19937_64 rng(2024);
  const int n = 100000;
  Moments hit, shorts, random;
  int max_count = 0;
  for (int i = 0; i < n; ++i) {
    Component which;
    const double z = model.sample(4.0, rng, &which);
    switch (which) {
      case Component::kHit: hit.add(z); break;
      case Component::kShort: shorts.add(z); EXPECT_LE(z, 4.0); break;
      case Component::kMax: ++max_count; EXPECT_EQ(z, 8.0); break;
      case Component::kRandom: random.add(z); break;
    }
  }
  // Proportions: binomial standard error sqrt(p (1 - p) / n) <= 0.0016; 5 of them allowed.
  EXPECT_NEAR(hit.count / double(n), 0.80, 0.008);
  EXPECT_NEAR(shorts.count / double(n), 0.10, 0.008);
  EXPECT_NEAR(max_count / double(n), 0.05, 0.005);
  EXPECT_NEAR(random.count / double(n), 0.05, 0.005);
  // Gaussian part: mean 4, sd 0.05.
  EXPECT_NEAR(hit.mean(), 4.0, 0.001);
  EXPECT_NEAR(hit.sd(), 0.05, 0.001);
  // Exponential (lambda 1) truncated to [0, 4]: mean 1 - 4 e^-4 / (1 - e^-4) = 0.92537.
  EXPECT_NEAR(shorts.mean(), 0.92537, 0.03);  // 3.5 standard errors
  // Uniform on [0, 8): mean 4, sd 8 / sqrt(12) = 2.3094.
  EXPECT_NEAR(random.mean(), 4.0, 0.15);  // 4.5 standard errors
  EXPECT_NEAR(random.sd(), 2.3094, 0.06);
}

TEST(LaserNoise, NoiseOffReadsTheTrueRangeAndNoReturnReadsMax) {
  sim::LaserNoiseConfig off;
  off.hit_sigma = 0.0;
  off.short_probability = off.max_probability = off.random_probability = 0.0;
  const sim::LaserNoiseModel model(off, 8.0);
  world::Mt19937_64 rng(1);
  EXPECT_EQ(model.sample(4.0, rng), 4.0);
  EXPECT_EQ(model.sample(9.5, rng), 8.0);
}

TEST(LaserNoise, GaussianSamplesStayInsideTheRange) {
  sim::LaserNoiseConfig c;
  c.hit_sigma = 0.5;
  c.short_probability = c.max_probability = c.random_probability = 0.0;
  const sim::LaserNoiseModel model(c, 8.0);
  world::Mt19937_64 rng(3);
  for (int i = 0; i < 10000; ++i) {
    const double z = model.sample(7.9, rng);
    ASSERT_GE(z, 0.0);
    ASSERT_LT(z, 8.0);
  }
}

TEST(LaserNoise, SameSeedSameReadings) {
  const sim::LaserNoiseModel model(sim::LaserNoiseConfig{}, 8.0);
  world::Mt19937_64 a(5), b(5);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(model.sample(3.0, a), model.sample(3.0, b));
}
