// The learned detection model: maximum-likelihood fits recover the
// parameters that generated the samples, and the held-out score picks the
// form the data came from.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "cameras/detection_model.h"
#include "cameras/pair_collector.h"
#include "world/random.h"

namespace cameras {
namespace {

// Jacobians that grow along the samples, as for a robot moving away from a camera.
Eigen::Matrix2d jacobian_at(double s) { return (0.004 + 0.02 * s) * Eigen::Matrix2d::Identity(); }

std::vector<DetectionSample> gaussian_samples(const Eigen::Vector2d& mean, double sx, double sy, double rho, int n,
                                              std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<DetectionSample> out;
  for (int i = 0; i < n; ++i) {
    const double a = world::standard_normal(rng), b = world::standard_normal(rng);
    const Eigen::Vector2d e(mean.x() + sx * a, mean.y() + sy * (rho * a + std::sqrt(1 - rho * rho) * b));
    const Eigen::Vector2d ref(1.0 + 0.01 * i, 2.0);
    out.push_back({ref + e, ref, jacobian_at(static_cast<double>(i) / n)});
  }
  return out;
}

std::vector<DetectionSample> projected_samples(double pixel_sigma, double floor_sigma, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<DetectionSample> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix2d j = jacobian_at(static_cast<double>(i % 100) / 100.0);
    const Eigen::Vector2d px(world::standard_normal(rng), world::standard_normal(rng));
    const Eigen::Vector2d fl(world::standard_normal(rng), world::standard_normal(rng));
    const Eigen::Vector2d e = pixel_sigma * j * px + floor_sigma * fl;
    out.push_back({e, Eigen::Vector2d::Zero(), j});
  }
  return out;
}

TEST(DetectionModel, GaussianFitRecoversMeanAndFullCovariance) {
  const auto samples = gaussian_samples({0.02, -0.01}, 0.15, 0.10, 0.5, 100000, 3);
  const DetectionModel m = fit_gaussian_model(samples);
  // Standard errors at n = 1e5: mean 0.15/316 = 0.5 mm; sd about 0.2 %.
  EXPECT_NEAR(m.mean.x(), 0.02, 0.002);
  EXPECT_NEAR(m.mean.y(), -0.01, 0.002);
  EXPECT_NEAR(std::sqrt(m.covariance(0, 0)), 0.15, 0.0015);
  EXPECT_NEAR(std::sqrt(m.covariance(1, 1)), 0.10, 0.001);
  EXPECT_NEAR(m.covariance(0, 1) / std::sqrt(m.covariance(0, 0) * m.covariance(1, 1)), 0.5, 0.01);
  EXPECT_DOUBLE_EQ(m.covariance(0, 1), m.covariance(1, 0));
}

TEST(DetectionModel, ProjectedFitRecoversPixelAndFloorSigmas) {
  const auto samples = projected_samples(0.8, 0.003, 20000, 5);
  const DetectionModel m = fit_projected_model(samples);
  EXPECT_EQ(m.kind, DetectionModel::Kind::kProjected);
  EXPECT_NEAR(m.pixel_sigma_px, 0.8, 0.04);
  EXPECT_NEAR(m.floor_sigma_m, 0.003, 0.0005);
}

TEST(DetectionModel, LogLikelihoodIsTheBivariateNormalDensity) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::kGaussian;
  m.mean.setZero();
  m.covariance = Eigen::Matrix2d::Identity() * 0.01;  // 10 cm
  const DetectionSample at_mean{{1.0, 1.0}, {1.0, 1.0}, Eigen::Matrix2d::Identity()};
  // 1 / (2 pi sigma^2) at the mean.
  EXPECT_NEAR(m.log_likelihood(at_mean), std::log(1.0 / (2.0 * M_PI * 0.01)), 1e-12);
  const DetectionSample off{{1.1, 1.0}, {1.0, 1.0}, Eigen::Matrix2d::Identity()};
  EXPECT_NEAR(m.log_likelihood(off), std::log(1.0 / (2.0 * M_PI * 0.01)) - 0.5, 1e-12);
}

TEST(DetectionModel, HeldOutScorePrefersTheFormTheDataCameFrom) {
  const auto projected = fit_detection_models(projected_samples(1.0, 0.001, 4000, 7));
  EXPECT_GT(projected.heldout_projected, projected.heldout_gaussian);
  EXPECT_EQ(projected.best().kind, DetectionModel::Kind::kProjected);
  EXPECT_EQ(projected.training + projected.heldout, 4000u);
  EXPECT_EQ(projected.training, 2000u);

  // A biased constant error: the projected model (zero mean) cannot follow it.
  const auto constant = fit_detection_models(gaussian_samples({0.05, 0.0}, 0.02, 0.02, 0.0, 4000, 9));
  EXPECT_GT(constant.heldout_gaussian, constant.heldout_projected);
  EXPECT_EQ(constant.best().kind, DetectionModel::Kind::kGaussian);
}

TEST(DetectionModel, TooFewSamplesAreRefused) {
  EXPECT_THROW(fit_gaussian_model(projected_samples(1.0, 0.01, 2, 1)), std::invalid_argument);
  EXPECT_THROW(fit_detection_models(projected_samples(1.0, 0.01, 20, 1), 20), std::invalid_argument);
}

TEST(DetectionModel, ErrorOfTheProjectedModelGrowsWithTheJacobian) {
  DetectionModel m;
  m.kind = DetectionModel::Kind::kProjected;
  m.pixel_sigma_px = 0.5;
  m.floor_sigma_m = 0.0;
  const Gaussian2 near = m.error(0.005 * Eigen::Matrix2d::Identity());
  const Gaussian2 far = m.error(0.02 * Eigen::Matrix2d::Identity());
  EXPECT_NEAR(std::sqrt(near.covariance(0, 0)), 0.0025, 1e-12);
  EXPECT_NEAR(std::sqrt(far.covariance(0, 0)), 0.01, 1e-12);
  EXPECT_EQ(kind_name(*parse_kind("projected")), "projected");
  EXPECT_FALSE(parse_kind("uniform"));
}

TEST(PairCollector, KeepsPairsSpacedFromTheLastKeptOneUpToTheTarget) {
  PairCollector c({0.2, 3});
  const auto pair = [](double x) { return CalibrationPair{{x, 0.0, 0.405}, {100.0, 100.0}}; };
  EXPECT_TRUE(c.offer(pair(0.0)));
  EXPECT_FALSE(c.offer(pair(0.19)));  // too close to the last kept
  EXPECT_TRUE(c.offer(pair(0.2)));
  EXPECT_FALSE(c.offer(pair(0.3)));
  EXPECT_FALSE(c.full());
  EXPECT_TRUE(c.offer(pair(0.0)));  // 0.2 m back from the last kept one is fine
  EXPECT_TRUE(c.full());
  EXPECT_FALSE(c.offer(pair(5.0)));  // full: nothing more
  EXPECT_EQ(c.pairs().size(), 3u);
}

}  // namespace
}  // namespace cameras
