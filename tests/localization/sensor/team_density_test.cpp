// TeamDensity: eq. 8's integral over the other robot's belief as a bounded
// mixture. A known detector gives the observation's Gaussian, turned by its
// heading; an uncertain one splits the mass; a spread cloud matches the
// plain N x M kernel sum; the detector's side needs the weighed pose's
// heading; the mixture stays within max_components; bad input is refused.

#include "localization/sensor/team_density.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "small_world.h"

namespace localization {
namespace {

using localization_test::particles_at;

RelativeObservation ahead(double x, double y, double var_x, double var_y) {
  RelativeObservation o;
  o.position = {x, y};
  o.covariance = Eigen::Vector2d(var_x, var_y).asDiagonal();
  return o;
}

double log_gaussian(const Eigen::Vector2d& d, const Eigen::Matrix2d& c) {
  return -std::log(2.0 * M_PI) - 0.5 * std::log(c.determinant()) - 0.5 * d.dot(c.inverse() * d);
}

constexpr double kOutlierDensity = 1.0 / 100.0;  // a 100 m^2 map

TEST(TeamDensity, AKnownDetectorGivesTheObservationsGaussianTurnedByItsHeading) {
  // Detector at (1, 2) facing +y; the other robot 2 m ahead, 0.2 m sd along
  // the line of sight and 0.1 m across: at (1, 4), 0.1 m sd in x, 0.2 in y.
  const ParticleSet detector = particles_at({{1, 2, M_PI / 2}, {1, 2, M_PI / 2}});
  TeamDensityParams p;
  p.outlier_weight = 0.0;
  const TeamDensity d = TeamDensity::of_detected(detector, world::Pose2(), ahead(2, 0, 0.04, 0.01), kOutlierDensity, p);
  EXPECT_EQ(d.components(), 1u);
  EXPECT_LT((d.mean() - Eigen::Vector2d(1, 4)).norm(), 1e-12);
  const Eigen::Matrix2d turned = Eigen::Vector2d(0.01 + 1e-6, 0.04 + 1e-6).asDiagonal();
  for (const Eigen::Vector2d& at : {Eigen::Vector2d(1, 4), Eigen::Vector2d(1.1, 4), Eigen::Vector2d(1, 4.3)})
    EXPECT_NEAR(d.log_at(at.x(), at.y(), 1, 0), log_gaussian(at - Eigen::Vector2d(1, 4), turned), 1e-9);
  // The detected side is heading-free: the weighed pose's heading does not matter.
  EXPECT_EQ(d.log_at(1.1, 4, 1, 0), d.log_at(1.1, 4, 0, 1));
}

TEST(TeamDensity, AnUncertainDetectorSplitsTheMassBetweenItsHypotheses) {
  // The detector is at (0, 0) facing +x or at (10, 0) facing -x: the other
  // robot 1 m ahead is at (1, 0) or (9, 0), half each.
  const ParticleSet detector = particles_at({{0, 0, 0}, {10, 0, M_PI}});
  const TeamDensity d = TeamDensity::of_detected(detector, world::Pose2(), ahead(1, 0, 0.01, 0.01), kOutlierDensity);
  EXPECT_EQ(d.components(), 2u);
  EXPECT_NEAR(d.log_at(1, 0, 1, 0), d.log_at(9, 0, 1, 0), 1e-9);
  const double peak = std::log(0.5 * 0.95) + log_gaussian(Eigen::Vector2d::Zero(), Eigen::Matrix2d::Identity() * (0.01 + 1e-6));
  EXPECT_NEAR(d.log_at(1, 0, 1, 0), peak, 1e-4);  // the outlier floor adds 5e-4 / m^2 to 7.6
  EXPECT_NEAR(d.log_at(5, 0, 1, 0), d.log_outlier(), 1e-12);  // between them: only the floor
  EXPECT_NEAR(d.log_outlier(), std::log(0.05 * kOutlierDensity), 1e-12);
  EXPECT_LT((d.mean() - Eigen::Vector2d(5, 0)).norm(), 1e-9);
}

TEST(TeamDensity, ASpreadDetectorMatchesThePlainKernelSumWithinFivePercent) {
  // 2,000 detector particles around (3, 3), 0.3 m and 0.1 rad sd; the
  // reference is eq. 8's integral as a sum of 2,000 turned Gaussians.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<world::Pose2> poses;
  for (int i = 0; i < 2000; ++i) poses.emplace_back(3 + 0.3 * n(rng), 3 + 0.3 * n(rng), 0.5 + 0.1 * n(rng));
  const ParticleSet detector = particles_at(poses);
  const RelativeObservation o = ahead(2.0, 0.3, 0.04, 0.01);
  TeamDensityParams p;
  p.outlier_weight = 0.0;
  const TeamDensity d = TeamDensity::of_detected(detector, world::Pose2(), o, kOutlierDensity, p);
  EXPECT_LE(d.components(), p.max_components);
  const auto reference = [&](const Eigen::Vector2d& at) {
    double sum = 0.0;
    for (const world::Pose2& q : poses) {
      const Eigen::Rotation2Dd r(q.theta);
      const Eigen::Vector2d mean = Eigen::Vector2d(q.x, q.y) + r * o.position;
      sum += std::exp(log_gaussian(at - mean, r.toRotationMatrix() * o.covariance * r.toRotationMatrix().transpose()));
    }
    return sum / static_cast<double>(poses.size());
  };
  const Eigen::Vector2d centre = Eigen::Vector2d(3, 3) + Eigen::Rotation2Dd(0.5) * o.position;
  const double peak = reference(centre);
  std::size_t checked = 0;
  for (double dx = -1.0; dx <= 1.0; dx += 0.25)
    for (double dy = -1.0; dy <= 1.0; dy += 0.25) {
      const Eigen::Vector2d at = centre + Eigen::Vector2d(dx, dy);
      const double want = reference(at);
      if (want < 0.05 * peak) continue;  // the tails: the floor's business
      EXPECT_NEAR(std::exp(d.log_at(at.x(), at.y(), 1, 0)) / want, 1.0, 0.05) << at.transpose();
      ++checked;
    }
  EXPECT_GT(checked, 20u);
}

TEST(TeamDensity, TheDetectorsSideWeighsByPoseWithItsHeading) {
  // The detected robot is at (5, 5); the detector saw it 2 m straight ahead.
  const ParticleSet detected = particles_at({{5, 5, 0}});
  const TeamDensity d = TeamDensity::of_detector(detected, world::Pose2(), ahead(2, 0, 0.01, 0.01), kOutlierDensity);
  const double facing_east = d.log_at(3, 5, 1, 0), facing_north = d.log_at(5, 3, 0, 1);
  EXPECT_GT(facing_east, std::log(10.0));  // the peak is 15 / m^2
  EXPECT_NEAR(facing_east, facing_north, 1e-6);
  EXPECT_NEAR(d.log_at(3, 5, -1, 0), d.log_outlier(), 1e-12);  // facing away: it could not have seen it
  EXPECT_LT((d.mean() - Eigen::Vector2d(5, 5)).norm(), 1e-12);
}

TEST(TeamDensity, MovesTheParticlesByTheMotionToTheStamp) {
  const ParticleSet detector = particles_at({{0, 0, 0}});
  const TeamDensity d = TeamDensity::of_detected(detector, world::Pose2(1, 0, M_PI / 2), ahead(1, 0, 0.01, 0.01),
                                                 kOutlierDensity);
  EXPECT_LT((d.mean() - Eigen::Vector2d(1, 1)).norm(), 1e-12);  // moved 1 m, turned left, then 1 m ahead
}

TEST(TeamDensity, AGlobalBeliefStaysWithinMaxComponents) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 30.0), a(-M_PI, M_PI);
  std::vector<world::Pose2> poses;
  for (int i = 0; i < 20000; ++i) poses.emplace_back(u(rng), u(rng) / 2, a(rng));
  TeamDensityParams p;
  p.max_components = 16;
  const TeamDensity d = TeamDensity::of_detected(particles_at(poses), world::Pose2(), ahead(2, 0, 0.04, 0.04),
                                                 kOutlierDensity, p);
  EXPECT_GE(d.components(), 2u);
  EXPECT_LE(d.components(), 16u);
}

TEST(TeamDensity, RefusesWhatItCannotUse) {
  const ParticleSet one = particles_at({{0, 0, 0}});
  EXPECT_THROW(TeamDensity::of_detected(ParticleSet{}, world::Pose2(), ahead(1, 0, 0.01, 0.01), kOutlierDensity),
               std::invalid_argument);
  EXPECT_THROW(TeamDensity::of_detected(one, world::Pose2(), ahead(1, 0, -0.01, 0.01), kOutlierDensity),
               std::invalid_argument);
  RelativeObservation skew = ahead(1, 0, 0.01, 0.01);
  skew.covariance(0, 1) = 0.005;
  EXPECT_THROW(TeamDensity::of_detector(one, world::Pose2(), skew, kOutlierDensity), std::invalid_argument);
  TeamDensityParams p;
  p.outlier_weight = 1.0;
  EXPECT_THROW(TeamDensity::of_detected(one, world::Pose2(), ahead(1, 0, 0.01, 0.01), kOutlierDensity, p),
               std::invalid_argument);
  EXPECT_THROW(TeamDensity::of_detected(one, world::Pose2(), ahead(1, 0, 0.01, 0.01), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace localization
