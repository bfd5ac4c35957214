#include "localization/sensor/camera_non_detection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/belief.h"
#include "small_world.h"

namespace localization {
namespace {

// A view over x in [0, 2]: a particle at (1.5, 2.5) is in it, one at
// (3.5, 2.5) is not. Detection rate 0.9: the first's weight times 0.1, so
// the weights go from 1/2, 1/2 to 0.05 / 0.55 and 0.5 / 0.55.
TEST(CameraNonDetectionModel, MissFactorsInTheViewOnly) {
  world::VisibilityRasterParams vp;
  vp.detection_rate = 0.9;
  const world::VisibilityRaster view("left", {{{0, 0}, {2, 0}, {2, 5}, {0, 5}}}, {}, *localization_test::wall_grid(), vp);
  Belief b;
  b.start(localization_test::particles_at({{1.5, 2.5, 0}, {3.5, 2.5, 0}}));
  CameraNonDetectionModel model;
  const std::vector<const world::VisibilityRaster*> rasters{&view};
  EXPECT_EQ(model.weigh(b, world::Pose2(), CameraNonDetection{0.0, rasters}), 1u);
  const std::vector<double> w = b.particles().weights();
  EXPECT_NEAR(w[0], 0.05 / 0.55, 1e-12);
  EXPECT_NEAR(w[1], 0.5 / 0.55, 1e-12);
  // The weights kept in step are the same ones.
  EXPECT_NEAR(b.weights_in_step().weight[0], 0.05 / 0.55, 1e-15);
  // Two cameras in one pass: the product of their factors (0.1 * 0.1).
  const std::vector<const world::VisibilityRaster*> twice{&view, &view};
  model.weigh(b, world::Pose2(), CameraNonDetection{0.0, twice});
  const std::vector<double> w2 = b.particles().weights();
  EXPECT_NEAR(w2[0] / w2[1], 0.1 * 0.01, 1e-12);
  EXPECT_EQ(model.count(), 3u);
}

// The motion moves the particle into the view: (3.5, 2.5) facing -x, 2 m ahead.
TEST(CameraNonDetectionModel, LooksUpWhereTheMotionTookTheParticle) {
  world::VisibilityRasterParams vp;
  vp.detection_rate = 0.9;
  const world::VisibilityRaster view("left", {{{0, 0}, {2, 0}, {2, 5}, {0, 5}}}, {}, *localization_test::wall_grid(), vp);
  Belief b;
  b.start(localization_test::particles_at({{3.5, 2.5, M_PI}, {3.5, 2.5, 0}}));
  CameraNonDetectionModel model;
  const std::vector<const world::VisibilityRaster*> rasters{&view};
  model.weigh(b, world::Pose2(2, 0, 0), CameraNonDetection{0.0, rasters});
  const std::vector<double> w = b.particles().weights();
  EXPECT_NEAR(w[0], 0.05 / 0.55, 1e-6);
}

}  // namespace
}  // namespace localization
