#include "localization/particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace localization {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LogSumExp, MatchesTheDirectSumForSmallValues) {
  EXPECT_NEAR(log_sum_exp({std::log(1.0), std::log(2.0), std::log(3.0)}), std::log(6.0), 1e-12);
}

TEST(LogSumExp, DoesNotUnderflowForThousandsOfBeams) {
  // exp(-2000) is 0 in double; the sum of two equal terms is still exact.
  EXPECT_NEAR(log_sum_exp({-2000.0, -2000.0}), -2000.0 + std::log(2.0), 1e-9);
}

TEST(LogSumExp, IgnoresMinusInfinityAndNaN) {
  EXPECT_NEAR(log_sum_exp({-kInf, std::log(4.0), std::nan("")}), std::log(4.0), 1e-12);
  EXPECT_EQ(log_sum_exp({-kInf, -kInf}), -kInf);
  EXPECT_EQ(log_sum_exp({}), -kInf);
}

TEST(LogAddExp, HandlesMinusInfinity) {
  EXPECT_NEAR(log_add_exp(std::log(1.0), std::log(3.0)), std::log(4.0), 1e-12);
  EXPECT_EQ(log_add_exp(-kInf, 2.5), 2.5);
  EXPECT_EQ(log_add_exp(-kInf, -kInf), -kInf);
}

TEST(ParticleSet, NormalizeMakesWeightsSumToOne) {
  ParticleSet p;
  p.resize(3);
  p.log_weight = {std::log(1.0) - 700.0, std::log(3.0) - 700.0, -kInf};
  EXPECT_NEAR(p.normalize(), std::log(4.0) - 700.0, 1e-9);
  const std::vector<double> w = p.weights();
  EXPECT_NEAR(w[0], 0.25, 1e-12);
  EXPECT_NEAR(w[1], 0.75, 1e-12);
  EXPECT_EQ(w[2], 0.0);
}

TEST(ParticleSet, CollapseLeavesWeightsUntouched) {
  ParticleSet p;
  p.resize(2);
  p.log_weight = {-kInf, std::nan("")};
  EXPECT_EQ(p.normalize(), -kInf);
  EXPECT_EQ(p.log_weight[0], -kInf);
  EXPECT_TRUE(std::isnan(p.log_weight[1]));
}

TEST(ParticleSet, EffectiveSampleSizeByHand) {
  ParticleSet p;
  p.resize(4);
  p.set_uniform_weights();
  EXPECT_NEAR(p.effective_sample_size(), 4.0, 1e-12);
  // Weights 0.5, 0.5, 0, 0: 1 / (0.25 + 0.25) = 2.
  p.log_weight = {std::log(0.5), std::log(0.5), -kInf, -kInf};
  EXPECT_NEAR(p.effective_sample_size(), 2.0, 1e-12);
}

TEST(Tempering, FullLikelihoodKeptWhenTheSampleSizeSurvives) {
  const std::vector<double> lw(4, std::log(0.25));
  EXPECT_EQ(tempering_factor(lw, {0.0, 0.0, -0.1, -0.1}, 0.5), 1.0);
}

TEST(Tempering, FactorKeepsTheTargetSampleSize) {
  // Two particles, one 100 nats worse: at full strength the size is 1; the
  // factor f giving size 1.8 solves (1 + e^-100f)^2 / (1 + e^-200f) = 1.8.
  const std::vector<double> lw(2, std::log(0.5));
  const std::vector<double> ll{0.0, -100.0};
  const double f = tempering_factor(lw, ll, 0.9);
  EXPECT_GT(f, 0.0);
  EXPECT_LT(f, 1.0);
  EXPECT_GE(tempered_effective_sample_size(lw, ll, f), 1.8 - 1e-9);
  EXPECT_LT(tempered_effective_sample_size(lw, ll, f * 1.05), 1.8);
}

TEST(EffectiveSampleSize, OfLogWeightsWithTheirTotalIsTheUntemperedSizeBitForBit) {
  // The filter sizes its joint log-weights with the total it already has.
  const std::vector<double> lw{std::log(0.1), std::log(0.2), std::log(0.3), std::log(0.4)};
  const std::vector<double> ll{-3.0, -1.25, -kInf, -0.5};
  std::vector<double> joint(lw.size());
  for (std::size_t i = 0; i < joint.size(); ++i) joint[i] = lw[i] + ll[i];
  const double size = effective_sample_size_of(joint, log_sum_exp(joint));
  EXPECT_EQ(size, tempered_effective_sample_size(lw, ll, 1.0));
  EXPECT_GT(size, 1.0);
  EXPECT_LT(size, 3.0);
  EXPECT_DOUBLE_EQ(effective_sample_size_of(std::vector<double>(5, 0.0), std::log(5.0)), 5.0);
  EXPECT_EQ(effective_sample_size_of(joint, -kInf), 0.0);
}

}  // namespace
}  // namespace localization
