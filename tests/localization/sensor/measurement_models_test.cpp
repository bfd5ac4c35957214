#include "localization/sensor/measurement_models.h"

#include <gtest/gtest.h>

#include <type_traits>

#include "localization/mcl.h"
#include "small_world.h"

namespace localization {
namespace {

// Each measurement finds its model; a type no model weighs finds none.
static_assert(std::is_same_v<ModelOf_t<CameraDetection>, CameraDetectionModel>);
static_assert(std::is_same_v<ModelOf_t<CameraNonDetection>, CameraNonDetectionModel>);
static_assert(std::is_same_v<ModelOf_t<PoseLogLikelihood>, PoseLikelihoodModel>);
static_assert(std::is_void_v<ModelOf_t<world::LaserScan>>);

// Mcl::weigh: the listed model's result at the stamp, nothing for a stamp
// older than the odometry kept.
TEST(MeasurementModels, MclWeighsByTheModelOfTheMeasurement) {
  MclConfig c;
  c.min_particles = c.max_particles = 10;
  Mcl mcl(c, localization_test::wall_grid(), 1);
  mcl.on_odometry({10.0, world::Pose2(0, 0, 0)});
  const std::function<double(const world::Pose2&)> flat = [](const world::Pose2&) { return 0.0; };
  const std::optional<double> now = mcl.weigh(PoseLogLikelihood{10.0, flat});
  ASSERT_TRUE(now.has_value());
  EXPECT_NEAR(*now, 0.0, 1e-12);  // every particle explains it alike
  EXPECT_EQ(mcl.size(), 10u);     // initialized globally first
  EXPECT_FALSE(mcl.weigh(PoseLogLikelihood{10.0 - Mcl::kOdometryHistorySeconds - 1.0, flat}).has_value());
}

}  // namespace
}  // namespace localization
