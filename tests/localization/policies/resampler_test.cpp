#include "localization/policies/resampler.h"

#include <gtest/gtest.h>

#include "small_world.h"

namespace localization {
namespace {

SampleSize fixed() {
  KldParams kld;
  kld.enabled = false;
  return SampleSize(kld, 1, 100);
}

TEST(Resampler, SelectiveKeepsASetWithEnoughEffectiveSamples) {
  const Resampler r(0.5, fixed());
  Belief b;
  b.start(localization_test::particles_at({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}));
  b.reweigh({0.0, 0.0, 0.0, -0.1});  // effective sample size near 4
  const std::vector<double> before = b.particles().log_weight;
  world::Mt19937_64 rng(1);
  const FreeSpace space(localization_test::wall_grid());
  r.resample(b, 0.0, rng, space);
  EXPECT_EQ(b.particles().log_weight, before);
  EXPECT_FALSE(b.weighed_since_resampling());
}

// All weight on particle 2: every sample drawn is it; with probability 1
// every sample is a uniform one instead, on free space, all injected.
TEST(Resampler, DrawsByWeightAndInjectsUniformSamples) {
  const Resampler r(std::nullopt, fixed());
  const FreeSpace space(localization_test::wall_grid());
  world::Mt19937_64 rng(1);
  Belief b;
  b.start(localization_test::particles_at({{0.5, 0.5, 0}, {1.5, 0.5, 0}, {2.5, 0.5, 0}, {3.5, 0.5, 0}}));
  b.reweigh({-INFINITY, -INFINITY, 0.0, -INFINITY});
  r.resample(b, 0.0, rng, space);
  for (double x : b.particles().x) EXPECT_EQ(x, 2.5);
  EXPECT_EQ(b.injected(), 0u);
  r.resample(b, 1.0, rng, space);
  EXPECT_EQ(b.injected(), 4u);
  for (std::size_t i = 0; i < b.size(); ++i)
    EXPECT_TRUE(space.map().is_free({b.particles().x[i], b.particles().y[i]}));
}

}  // namespace
}  // namespace localization
