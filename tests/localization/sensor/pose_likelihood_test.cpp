#include "localization/sensor/pose_likelihood.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/belief.h"
#include "small_world.h"

namespace localization {
namespace {

// Particles at the origin facing +x and +y, moved 1 m ahead: the function
// sees (1, 0) and (0, 1). Log-likelihood -y: weights e^0 and e^-1, normalised.
TEST(PoseLikelihoodModel, SeesEachParticleMovedByTheMotion) {
  Belief b;
  b.start(localization_test::particles_at({{0, 0, 0}, {0, 0, M_PI / 2}}));
  PoseLikelihoodModel model;
  const std::function<double(const world::Pose2&)> f = [](const world::Pose2& p) { return -p.y; };
  const double log_marginal = model.weigh(b, world::Pose2(1, 0, 0), PoseLogLikelihood{std::nullopt, f});
  EXPECT_NEAR(log_marginal, std::log(0.5 * (1.0 + std::exp(-1.0))), 1e-12);
  const std::vector<double> w = b.particles().weights();
  EXPECT_NEAR(w[0], 1.0 / (1.0 + std::exp(-1.0)), 1e-12);
}

}  // namespace
}  // namespace localization
