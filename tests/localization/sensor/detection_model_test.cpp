// The positive detection model (eq. 7/8) against its closed form, and the
// filter's use of it.
#include "localization/sensor/detection_model.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

#include "localization/mcl.h"
#include "office_driver.h"

namespace localization {
namespace {

using localization_test::office_grid;

using localization_test::small_config;

const Eigen::Matrix2d kCovariance = (Eigen::Matrix2d() << 0.04, 0.01, 0.01, 0.0225).finished();

DetectionObservation detection_at(const Eigen::Vector2d& p, const Eigen::Matrix2d& covariance = kCovariance) {
  return {0.0, "cam", p, covariance};
}

double free_area(const world::OccupancyGrid& g) {
  return static_cast<double>(g.count(world::OccupancyGrid::kFree)) * g.resolution() * g.resolution();
}

TEST(DetectionModel, WithoutOutliersTheLogRatioIsTheGaussians) {
  const DetectionModel model({0.0}, *office_grid());
  const DetectionLikelihood l = model(detection_at({5, 3}));
  const Eigen::Matrix2d info = kCovariance.inverse();
  const Eigen::Vector2d a(5.1, 2.8), b(4.7, 3.3);
  const double expected = -0.5 * ((a - Eigen::Vector2d(5, 3)).dot(info * (a - Eigen::Vector2d(5, 3))) -
                                  (b - Eigen::Vector2d(5, 3)).dot(info * (b - Eigen::Vector2d(5, 3))));
  EXPECT_NEAR(l.at(a.x(), a.y()) - l.at(b.x(), b.y()), expected, 1e-12);
  // The peak is the normalised density 1 / (2 pi sqrt(det)).
  EXPECT_NEAR(std::exp(l.at(5, 3)), 1.0 / (2.0 * M_PI * std::sqrt(kCovariance.determinant())), 1e-9);
  // Heading does not matter.
  EXPECT_EQ(l(world::Pose2(5.1, 2.8, 0.0)), l(world::Pose2(5.1, 2.8, 2.0)));
}

TEST(DetectionModel, DensityIntegratesToOneOverTheFreeArea) {
  // (1 - eps) of the Gaussian plus eps / A times the area integrated over.
  const double eps = 0.05, area = free_area(*office_grid());
  const DetectionModel model({eps}, *office_grid());
  EXPECT_NEAR(model.outlier_density(), 1.0 / area, 1e-15);
  const DetectionLikelihood l = model(detection_at({5, 3}));
  const double step = 0.005, half = 1.5;  // +-1.5 m: > 7 sigma
  double sum = 0.0;
  for (double x = 5 - half + step / 2; x < 5 + half; x += step)
    for (double y = 3 - half + step / 2; y < 3 + half; y += step) sum += std::exp(l.at(x, y)) * step * step;
  EXPECT_NEAR(sum, (1.0 - eps) + eps * (2 * half) * (2 * half) / area, 1e-6);
}

TEST(DetectionModel, OutlierFloorBoundsTheRatio) {
  const double eps = 0.05, u = 1.0 / free_area(*office_grid());
  const DetectionModel model({eps}, *office_grid());
  const DetectionLikelihood l = model(detection_at({5, 3}));
  const double peak = (1 - eps) / (2 * M_PI * std::sqrt(kCovariance.determinant())) + eps * u;
  EXPECT_NEAR(l.at(5, 3), std::log(peak), 1e-12);
  EXPECT_NEAR(l.at(25, -40), std::log(eps * u), 1e-12);  // far: the floor exactly
  EXPECT_NEAR(l.at(5, 3) - l.at(15, 9), std::log(peak / (eps * u)), 1e-12);
}

TEST(DetectionModel, RejectsBadInput) {
  EXPECT_THROW(DetectionModel({1.0}, *office_grid()), std::invalid_argument);
  EXPECT_THROW(DetectionModel({-0.1}, *office_grid()), std::invalid_argument);
  const DetectionModel model({}, *office_grid());
  EXPECT_THROW(model(detection_at({5, 3}, Eigen::Matrix2d::Zero())), std::invalid_argument);
  EXPECT_THROW(model(detection_at({5, 3}, (Eigen::Matrix2d() << 1, 0.5, 0, 1).finished())), std::invalid_argument);
  EXPECT_THROW(model(detection_at({NAN, 3})), std::invalid_argument);
}

TEST(DetectionModel, FilterMultipliesEachWeightByTheModelAtTheParticle) {
  Mcl mcl(small_config(), office_grid(), 3);
  mcl.initialize_global();
  const DetectionModel model({}, *office_grid());
  const DetectionObservation d = detection_at({7, 2});
  ASSERT_TRUE(mcl.apply_detection(model, d));
  const DetectionLikelihood l = model(d);
  // Weights were uniform: log-weight differences are likelihood differences.
  const std::vector<double>& lw = mcl.particles().log_weight;
  for (std::size_t i = 1; i < mcl.size(); i += 97)
    EXPECT_NEAR(lw[i] - lw[0], l.at(mcl.xs()[i], mcl.ys()[i]) - l.at(mcl.xs()[0], mcl.ys()[0]), 1e-9);
  double sum = 0.0;
  for (double w : mcl.weights()) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(mcl.detection_count(), 1u);
}

TEST(DetectionModel, OneFalseDetectionDoesNotWipeOutTheTrack) {
  // Tracking at (7, 2); a false detection 8 m away. With the floor, every
  // particle gets the same factor and the weights stay as they were; without
  // it, the particle nearest the false detection takes everything.
  for (const double eps : {0.05, 0.0}) {
    Mcl mcl(small_config(), office_grid(), 4);
    mcl.initialize_gaussian(world::Pose2(7, 2, 0), Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal());
    ASSERT_TRUE(mcl.apply_detection(DetectionModel({eps}, *office_grid()), detection_at({15, 2})));
    if (eps > 0.0)
      EXPECT_NEAR(mcl.effective_sample_size(), 2000.0, 1e-6);
    else
      EXPECT_LT(mcl.effective_sample_size(), 3.0);
  }
}

TEST(DetectionModel, CollapseIsIgnoredAsByTheHook) {
  Mcl mcl(small_config(), office_grid(), 5);
  mcl.initialize_gaussian(world::Pose2(7, 2, 0), Eigen::Matrix3d::Identity() * 1e-4);
  ASSERT_TRUE(mcl.apply_log_likelihood_at(0.0, [](const world::Pose2&) { return -INFINITY; }));
  EXPECT_EQ(mcl.collapse_count(), 1u);
  EXPECT_NEAR(mcl.effective_sample_size(), 2000.0, 1e-6);
  EXPECT_EQ(mcl.random_sample_probability(), 1.0);
}

}  // namespace
}  // namespace localization
