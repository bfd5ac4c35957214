#include "localization/policies/tempering.h"

#include <gtest/gtest.h>

#include "localization/belief.h"
#include "localization/config.h"
#include "small_world.h"

namespace localization {
namespace {

TEST(Tempering, InjectedSamplesWinWhenTheirJointMassIsLarger) {
  EXPECT_TRUE(Tempering::injected_samples_win({0.0, 0.0, 5.0}, 1));
  EXPECT_FALSE(Tempering::injected_samples_win({5.0, 0.0, 0.0}, 1));
  EXPECT_FALSE(Tempering::injected_samples_win({0.0, 0.0, 5.0}, 0));
}

// 100 samples and log-likelihoods -i: about two effective, far below half.
// Spread along 99 m they are no one hypothesis: tempered by
// tempering_factor's factor. All at one pose they are: not tempered.
TEST(Tempering, TemperedWhileNotTrackingOneHypothesis) {
  MclConfig c;
  c.tempering_min_ess_fraction = 0.5;
  const Tempering t(c);
  std::vector<world::Pose2> spread, together(100, world::Pose2(1, 1, 0));
  std::vector<double> ll(100);
  for (int i = 0; i < 100; ++i) {
    spread.emplace_back(i * 1.0, 0.0, 0.0);
    ll[i] = -i;
  }
  Belief lost, tracking;
  lost.start(localization_test::particles_at(spread));
  tracking.start(localization_test::particles_at(together));
  std::vector<double> joint(100);
  for (int i = 0; i < 100; ++i) joint[i] = lost.particles().log_weight[i] + ll[i];
  const double lm = log_sum_exp(joint);
  const double expected = tempering_factor(lost.particles().log_weight, ll, 0.5);
  EXPECT_LT(expected, 1.0);
  EXPECT_EQ(t.factor(lost, ll, joint, lm, std::nullopt, true), expected);
  EXPECT_FALSE(t.tracking_one_hypothesis(lost));
  EXPECT_TRUE(t.tracking_one_hypothesis(tracking));
  EXPECT_EQ(t.factor(tracking, ll, joint, lm, std::nullopt, true), 1.0);
  // Off: never.
  c.tempering_min_ess_fraction = 0.0;
  EXPECT_EQ(Tempering(c).factor(lost, ll, joint, lm, std::nullopt, true), 1.0);
}

}  // namespace
}  // namespace localization
