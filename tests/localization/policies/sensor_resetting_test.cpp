#include "localization/policies/sensor_resetting.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/belief.h"
#include "small_world.h"

namespace localization {
namespace {

// Ten particles at (0.5, 0.5), the last two the lightest; share 0.2: those
// two are drawn at the detection (2.5, 2.5) with 0.1 of the weight each,
// the other eight keep 0.8 in their old proportions.
TEST(SensorResetting, TheLightestGoToTheDetectionWithTheirShare) {
  Belief b;
  b.start(localization_test::particles_at(std::vector<world::Pose2>(10, world::Pose2(0.5, 0.5, 0))));
  std::vector<double> ll(10, 0.0);
  ll[8] = ll[9] = -1.0;
  b.reweigh(ll);
  DetectionObservation d;
  d.position = Eigen::Vector2d(2.5, 2.5);
  d.covariance = Eigen::Matrix2d::Identity() * 1e-4;
  SensorResetting s;
  world::Mt19937_64 rng(2);
  s.reset(b, rng, *localization_test::wall_grid(), d, 0.2, world::Pose2());
  const ParticleSet& p = b.particles();
  const std::vector<double> w = p.weights();
  for (int i = 8; i < 10; ++i) {
    EXPECT_NEAR(p.x[i], 2.5, 0.05);
    EXPECT_NEAR(p.y[i], 2.5, 0.05);
    EXPECT_NEAR(w[i], 0.1, 1e-12);
  }
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(w[i], 0.1, 1e-12);
  EXPECT_EQ(s.count(), 1u);
  EXPECT_TRUE(b.weighed_since_resampling());
}

}  // namespace
}  // namespace localization
