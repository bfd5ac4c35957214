#include "localization/policies/sample_size.h"

#include <gtest/gtest.h>

#include "localization/policies/kld.h"
#include "small_world.h"

namespace localization {
namespace {

// KLD off: the count stays, and with random probability 0.5 and rounding 0
// half of 4 are uniform: 2 drawn.
TEST(SampleSize, FixedCountWithUniformSamples) {
  KldParams kld;
  kld.enabled = false;
  const SampleSize s(kld, 1, 100);
  const ParticleSet p = localization_test::particles_at({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const SampleSize::Draw d = s.draw(p, std::vector<double>(4, 0.25), 0.5, 0.5, 0.0);
  EXPECT_EQ(d.count, 4u);
  EXPECT_EQ(d.drawn, (std::vector<std::size_t>{1, 3}));  // pointers at 0.25 and 0.75 of the total
}

// One bin: the bound is 1, so the count stays at the floor.
TEST(SampleSize, OneBinNeedsNoMoreThanTheMinimum) {
  const SampleSize s(KldParams{}, 10, 1000);
  const ParticleSet p = localization_test::particles_at(std::vector<world::Pose2>(50, world::Pose2(0.1, 0.1, 0.01)));
  const SampleSize::Draw d = s.draw(p, std::vector<double>(50, 0.02), 0.3, 0.0, 0.0);
  EXPECT_EQ(d.count, 10u);
  EXPECT_EQ(d.drawn.size(), 10u);
}

// 200 particles each in a bin of its own: the count grows until it covers
// the bound of the bins its own draw occupies.
TEST(SampleSize, KldCountCoversTheBoundOfItsOwnDraw) {
  KldParams kld;
  const SampleSize s(kld, 10, 5000);
  std::vector<world::Pose2> poses;
  for (int i = 0; i < 200; ++i) poses.emplace_back(i * 1.0, 0.0, 0.0);
  const ParticleSet p = localization_test::particles_at(poses);
  const SampleSize::Draw d = s.draw(p, std::vector<double>(200, 0.005), 0.5, 0.0, 0.0);
  BinCounter bins(kld.bin_size_xy, kld.bin_size_theta);
  for (std::size_t i : d.drawn) bins.add(p.x[i], p.y[i], p.theta[i]);
  EXPECT_GT(d.count, 10u);
  EXPECT_GE(static_cast<double>(d.count), kld_sample_bound(bins.count(), kld.error, kld.quantile));
  EXPECT_EQ(bins.count(), 200u);  // every particle drawn, more than once
}

}  // namespace
}  // namespace localization
