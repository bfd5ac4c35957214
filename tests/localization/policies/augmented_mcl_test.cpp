#include "localization/policies/augmented_mcl.h"

#include <gtest/gtest.h>

#include <cmath>

namespace localization {
namespace {

// alpha_slow 0.5, alpha_fast 0.9: after likelihoods 1 then 0.5 the slow
// average is 0.5 + 0.25 = 0.75, the fast one 0.1 + 0.45 = 0.55, so a
// sample is replaced with probability 1 - 0.55 / 0.75.
TEST(AugmentedMcl, RandomSamplesWhileTheFastAverageIsBelowTheSlowOne) {
  RecoveryParams r;
  r.alpha_slow = 0.5;
  r.alpha_fast = 0.9;
  r.random_fraction = 0.0;
  AugmentedMcl a(r);
  EXPECT_EQ(a.random_sample_probability(false), 0.0);
  a.update(0.0);
  EXPECT_EQ(a.random_sample_probability(false), 0.0);
  a.update(std::log(0.5));
  EXPECT_NEAR(a.random_sample_probability(false), 1.0 - 0.55 / 0.75, 1e-12);
  EXPECT_EQ(a.random_sample_probability(true), 1.0);  // a collapse draws them all
  a.restart();
  EXPECT_EQ(a.random_sample_probability(false), 0.0);
}

TEST(AugmentedMcl, AFixedShareAndNoAveragesWhenOff) {
  RecoveryParams r;
  r.alpha_slow = 0.0;
  r.random_fraction = 0.1;
  AugmentedMcl a(r);
  a.update(0.0);
  a.update(-50.0);
  EXPECT_NEAR(a.random_sample_probability(false), 0.1, 1e-15);
}

}  // namespace
}  // namespace localization
