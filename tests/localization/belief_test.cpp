#include "localization/belief.h"

#include <gtest/gtest.h>

#include <cmath>

#include "small_world.h"

namespace localization {
namespace {

using localization_test::particles_at;

Belief four() {
  Belief b;
  b.start(particles_at({{0, 0, 0}, {1, 0, M_PI / 2}, {2, 0, 0}, {3, 0, 0}}));
  return b;
}

TEST(Belief, StartsUniformWithNothingPending) {
  const Belief b = four();
  ASSERT_EQ(b.size(), 4u);
  for (double l : b.particles().log_weight) EXPECT_DOUBLE_EQ(l, -std::log(4.0));
  EXPECT_FALSE(b.weighed_since_resampling());
  EXPECT_FALSE(b.collapsed());
  EXPECT_EQ(b.injected(), 0u);
  EXPECT_EQ(b.tracked(), 4u);
}

// Weights 1/4 each, likelihoods 1, 3, 0, 0: the marginal is (1 + 3) / 4 = 1
// and the weights become 1/4, 3/4, 0, 0.
TEST(Belief, ReweighReturnsTheMarginalAndNormalises) {
  Belief b = four();
  const double log_marginal = b.reweigh({0.0, std::log(3.0), -INFINITY, -INFINITY});
  EXPECT_NEAR(log_marginal, 0.0, 1e-15);
  const std::vector<double> w = b.particles().weights();
  EXPECT_NEAR(w[0], 0.25, 1e-15);
  EXPECT_NEAR(w[1], 0.75, 1e-15);
  EXPECT_EQ(w[2], 0.0);
  EXPECT_TRUE(b.weighed_since_resampling());
  EXPECT_FALSE(b.collapsed());
}

TEST(Belief, ACollapseKeepsTheWeightsAndIsCounted) {
  Belief b = four();
  EXPECT_EQ(b.reweigh(std::vector<double>(4, -INFINITY)), -INFINITY);
  EXPECT_TRUE(b.collapsed());
  EXPECT_EQ(b.collapse_count(), 1u);
  for (double l : b.particles().log_weight) EXPECT_DOUBLE_EQ(l, -std::log(4.0));
  b.resampled(std::nullopt, 0);  // a resampling that kept the set clears both
  EXPECT_FALSE(b.collapsed());
  EXPECT_FALSE(b.weighed_since_resampling());
}

TEST(Belief, WeightsInStepAreTheExponentialsUntilAnotherChange) {
  Belief b = four();
  Belief::WeightsInStep s = b.weights_in_step();
  EXPECT_DOUBLE_EQ(s.weight[1], 0.25);
  s.weight[1] = 0.5;  // an update that keeps them in step (not exactly exp any more)
  EXPECT_EQ(b.weights_in_step().weight[1], 0.5);
  b.reweigh({0.0, 0.0, 0.0, 0.0});  // another change of the weights: computed again
  EXPECT_DOUBLE_EQ(b.weights_in_step().weight[1], 0.25);
}

TEST(Belief, FloatHeadingsFollowThePoses) {
  Belief b = four();
  EXPECT_EQ(b.float_headings().cos[0], 1.0f);
  EXPECT_NEAR(b.float_headings().sin[1], 1.0f, 1e-7);
  b.move().theta[0] = M_PI / 2;
  EXPECT_NEAR(b.float_headings().cos[0], 0.0f, 1e-7);
}

TEST(Belief, InjectedSamplesAreNotTracked) {
  Belief b = four();
  b.resampled(particles_at({{0, 0, 0}, {0, 0, 0}, {5, 5, 0}}), 1);
  EXPECT_EQ(b.size(), 3u);
  EXPECT_EQ(b.injected(), 1u);
  EXPECT_EQ(b.tracked(), 2u);
}

TEST(Belief, RedistributingIsEvidence) {
  Belief b = four();
  b.reweigh(std::vector<double>(4, -INFINITY));
  b.redistribute().x[0] = 9.0;
  EXPECT_TRUE(b.weighed_since_resampling());
  EXPECT_FALSE(b.collapsed());
  EXPECT_EQ(b.particles().x[0], 9.0);
}

}  // namespace
}  // namespace localization
