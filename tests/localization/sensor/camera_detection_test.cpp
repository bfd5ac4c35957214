#include "localization/sensor/camera_detection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/belief.h"
#include "small_world.h"

namespace localization {
namespace {

// Two particles at the origin, headings 0 and pi/2, moved 1 m ahead: at
// (1, 0) and (0, 1). A detection at (1, 0), variance 0.01 m^2, no outliers:
// the second is sqrt(2) m off, exp(-0.5 * 2 / 0.01) = exp(-100) times less likely.
TEST(CameraDetectionModel, WeighsEachParticleWhereTheMotionTookIt) {
  Belief b;
  b.start(localization_test::particles_at({{0, 0, 0}, {0, 0, M_PI / 2}}));
  CameraDetectionModel model;
  const DetectionLikelihood at_one(Eigen::Vector2d(1, 0), Eigen::Matrix2d::Identity() * 0.01, 0.0, 1.0);
  const double inlier = model.weigh(b, world::Pose2(1, 0, 0), CameraDetection{0.0, at_one});
  EXPECT_EQ(inlier, 1.0);  // no outliers: the belief explains it
  EXPECT_NEAR(b.particles().log_weight[0], 0.0, 1e-12);
  EXPECT_NEAR(b.particles().log_weight[1], -100.0, 1e-4);  // float headings: 6e-8 of 1 m
  EXPECT_EQ(model.count(), 1u);
}

// With outliers eps 0.5 over a density of 1 / m^2 and a detection far from
// every particle, nearly all of p(detection | belief) is the outlier part.
TEST(CameraDetectionModel, AnUnexplainedDetectionHasALowInlierProbability) {
  Belief b;
  b.start(localization_test::particles_at({{0, 0, 0}}));
  CameraDetectionModel model;
  const DetectionLikelihood far(Eigen::Vector2d(3, 0), Eigen::Matrix2d::Identity() * 0.01, 0.5, 1.0);
  EXPECT_LT(model.weigh(b, world::Pose2(), CameraDetection{0.0, far}), 1e-100);
}

}  // namespace
}  // namespace localization
