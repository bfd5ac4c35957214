// RobotDetectionModel: a team member's detection weighs the belief where the
// motion took each particle, and a wrong one (the robot seen where none of
// its particles are) leaves the belief's shape to the outlier floor.

#include "localization/sensor/robot_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "localization/belief.h"
#include "localization/sensor/measurement_models.h"
#include "small_world.h"

namespace localization {
namespace {

using localization_test::particles_at;

static_assert(std::is_same_v<ModelOf_t<RobotDetection>, RobotDetectionModel>);

RobotDetection seen_at(const world::Pose2& detector, double outlier_weight) {
  RelativeObservation o;
  o.position = {1.0, 0.0};
  o.covariance = Eigen::Matrix2d::Identity() * 0.01;
  TeamDensityParams p;
  p.outlier_weight = outlier_weight;
  return {0.0, std::make_shared<const TeamDensity>(TeamDensity::of_detected(particles_at({detector}), world::Pose2(),
                                                                            o, 1.0 / 100.0, p))};
}

TEST(RobotDetectionModel, WeighsEachParticleWhereTheMotionTookIt) {
  // Two hypotheses of the detected robot, at (1, 0) and (0, 1) once moved
  // 1 m ahead; the detector at the origin facing +x puts it at (2, 0) - 1 m = (1, 0).
  Belief b;
  b.start(particles_at({{0, 0, 0}, {0, 0, M_PI / 2}}));
  RobotDetectionModel model;
  const RobotDetection d = seen_at({0, 0, 0}, 0.0);
  EXPECT_NEAR(model.weigh(b, world::Pose2(1, 0, 0), d), 1.0, 1e-12);
  EXPECT_NEAR(b.particles().log_weight[0], 0.0, 1e-9);
  EXPECT_LT(b.particles().log_weight[1], -90.0);  // sqrt(2) m off at 0.1 m sd: about exp(-100)
  EXPECT_EQ(model.count(), 1u);
}

TEST(RobotDetectionModel, AWrongDetectionLeavesTheBeliefToTheOutlierFloor) {
  // The robot's belief is at (5, 5) and (8, 5); a teammate reports it at (1, 0).
  Belief b;
  b.start(particles_at({{5, 5, 0}, {8, 5, 0}, {5.1, 5, 0}}));
  const std::vector<double> before = b.particles().log_weight;
  RobotDetectionModel model;
  const double inlier = model.weigh(b, world::Pose2(), seen_at({0, 0, 0}, 0.05));
  EXPECT_LT(inlier, 1e-6);  // the belief cannot explain it
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_NEAR(b.particles().log_weight[i], before[i], 1e-9);  // every particle got the floor alike
}

TEST(RobotDetectionModel, ADetectionWithoutADensityIsRefused) {
  Belief b;
  b.start(particles_at({{0, 0, 0}}));
  RobotDetectionModel model;
  EXPECT_THROW(model.weigh(b, world::Pose2(), RobotDetection{}), std::invalid_argument);
}

}  // namespace
}  // namespace localization
