// Camera detections in the running filter: the capture-time (latency)
// correction, and global localization collapsed by one detection.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "localization/mcl.h"
#include "office_driver.h"
#include "world/random.h"

namespace localization {
namespace {

using localization_test::office_grid;

// A robot at 0.3 m/s turning at 0.4 rad/s; odometry exact but in its own
// frame (a rigid offset from the world), so a wrong frame shows.
world::Pose2 true_pose(double t) {
  const double v = 0.3, w = 0.4;
  const double theta = 0.3 + w * t;
  return {7.0 + v / w * (std::sin(theta) - std::sin(0.3)), 2.0 - v / w * (std::cos(theta) - std::cos(0.3)), theta};
}
const world::Pose2 kOdometryFrame(-3.0, 11.0, 2.0);  // world -> odometry frame origin

double posterior_mean_error(const Mcl& mcl, const Eigen::Vector2d& truth) {
  // Weighted mean of the particles moved to now (mean_sample_distance's
  // frame), against the truth now.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  const std::vector<double> w = mcl.weights();
  const world::Pose2 now = *mcl.odometry_at(1e9), at_update = *mcl.odometry_at(0.0);
  const world::Pose2 since = at_update.between(now);
  for (std::size_t i = 0; i < mcl.size(); ++i) mean += w[i] * mcl.particles().pose(i).transform_point(since.translation());
  return (mean - truth).norm();
}

// One run: particles around the true start, 2 s of odometry at 10 Hz, then
// a detection of the true position captured 0.3 s before the latest
// odometry. Returns the posterior mean error (m) with the capture-time
// correction or treating the detection as current.
double lagged_detection_error(std::uint64_t seed, bool corrected) {
  MclConfig c;
  c.kld.enabled = false;
  c.min_particles = c.max_particles = 20000;
  Mcl mcl(c, office_grid(), seed);
  mcl.initialize_gaussian(true_pose(0), Eigen::Vector3d(0.09, 0.09, 0.0004).asDiagonal());
  const double end = 2.0, latency = 0.3;
  for (int k = 0; k <= 20; ++k) mcl.on_odometry({0.1 * k, kOdometryFrame.compose(true_pose(0.1 * k))});
  const DetectionModel model({}, *office_grid());
  const DetectionObservation d{end - latency, "cam", true_pose(end - latency).translation(), Eigen::Matrix2d::Identity() * 0.0025};
  if (corrected)
    EXPECT_TRUE(mcl.apply_detection(model, d));
  else
    mcl.apply_log_likelihood(model(d));
  return posterior_mean_error(mcl, true_pose(end).translation());
}

TEST(DetectionLatency, CaptureTimeCorrectionBeatsTreatingTheDetectionAsCurrent) {
  // 0.3 s at 0.3 m/s: the robot moved 9 cm since the frame was captured.
  double sum_corrected = 0.0, sum_current = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    sum_corrected += lagged_detection_error(seed, true);
    sum_current += lagged_detection_error(seed, false);
  }
  const double corrected = sum_corrected / 5, current = sum_current / 5;
  std::printf("[ figures ] posterior mean error, 0.3 s latency at 0.3 m/s: corrected %.4f m, as current %.4f m\n",
              corrected, current);
  EXPECT_GT(current, 0.07);    // about the 9 cm travelled, pulled back by the prior's 0.3 m
  EXPECT_LT(corrected, 0.02);  // the detection's own noise is 5 cm over 20 000 particles
}

TEST(DetectionLatency, StampOlderThanTheHistoryIsRefused) {
  MclConfig c;
  c.min_particles = 200;
  c.max_particles = 2000;
  Mcl mcl(c, office_grid(), 2);
  mcl.initialize_gaussian(world::Pose2(7, 2, 0), Eigen::Matrix3d::Identity() * 1e-4);
  for (int k = 0; k <= 100; ++k) mcl.on_odometry({0.1 * k, world::Pose2(0.01 * k, 0, 0)});
  const DetectionModel model({}, *office_grid());
  const std::vector<double> before = mcl.particles().log_weight;
  EXPECT_FALSE(mcl.apply_detection(model, {10.0 - Mcl::kOdometryHistorySeconds - 0.5, "cam", {7, 2}, Eigen::Matrix2d::Identity() * 0.01}));
  EXPECT_EQ(mcl.particles().log_weight, before);
  EXPECT_EQ(mcl.detection_count(), 0u);
  EXPECT_TRUE(mcl.apply_detection(model, {9.0, "cam", {7, 2}, Eigen::Matrix2d::Identity() * 0.01}));
}

TEST(DetectionLatency, CaptureBeforeTheLastUpdateMovesParticlesBack) {
  // Noiseless motion; the robot faces +y in the world, odometry x is its
  // forward. An update at 1 s moved the particles 0.5 m; a frame captured
  // at 0.5 s (odometry 0.25 m) sees them 0.25 m back, and one at 1.2 s
  // (0.6 m, after the update) 0.1 m ahead of the updated particles.
  MclConfig c;
  c.min_particles = c.max_particles = 200;
  c.kld.enabled = false;
  c.motion = OdometryMotionParams{0.0, 0.0, 0.0, 0.0};
  Mcl mcl(c, office_grid(), 3);
  mcl.initialize_gaussian(world::Pose2(7, 2, M_PI / 2), Eigen::Matrix3d::Zero());
  for (int k = 0; k <= 12; ++k) {
    mcl.on_odometry({0.1 * k, world::Pose2(0.05 * k, 0, 0)});
    if (k == 0 || k == 10) {
      // The scan where the robot is (a scan of the start pose after 0.5 m of
      // odometry would have the odometry check take the laser's motion).
      const double y = 2.0 + 0.05 * k;
      localization_test::OfficeDriver d(office_grid(), {{7, y}, {7, y + 1.0}}, 0, {}, 1);
      mcl.on_laser(d.scan());
    }
  }
  ASSERT_EQ(mcl.update_count(), 2u);
  ASSERT_NEAR(mcl.ys()[0], 2.5, 1e-9);
  for (const auto& [stamp, expected_y] : {std::pair{0.5, 2.25}, std::pair{1.2, 2.6}, std::pair{0.0, 2.0}}) {
    world::Pose2 seen;
    ASSERT_TRUE(mcl.apply_log_likelihood_at(stamp, [&](const world::Pose2& p) {
      seen = p;
      return 0.0;
    }));
    EXPECT_NEAR(seen.x, 7.0, 1e-9) << stamp;
    EXPECT_NEAR(seen.y, expected_y, 1e-9) << stamp;
  }
}

TEST(DetectionFilter, OneDetectionEndsGlobalLocalization) {
  // Global localization in the office (its rooms look alike to the laser in
  // the first seconds); one detection of the true position 3 s in.
  int converged_with = 0, converged_without = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (const bool with_detection : {true, false}) {
      const auto grid = office_grid();
      Mcl mcl(MclConfig{}, grid, seed);
      mcl.initialize_global();
      localization_test::OfficeDriver driver(grid, localization_test::office_loop(), 0, {}, seed);
      const DetectionModel model({}, *grid);
      world::Pose2 truth;
      for (int k = 0; k < 35; ++k) {  // 3.5 s
        driver.step();
        mcl.on_odometry(driver.odometry());
        mcl.on_laser(driver.scan());
        truth = driver.truth();
        if (with_detection && k == 29) {
          // Captured now, sigma 0.15 m (the paper's model error).
          const Eigen::Vector2d seen = truth.translation();
          mcl.apply_detection(model, {driver.time(), "cam", seen, Eigen::Matrix2d::Identity() * 0.0225});
        }
      }
      const double error = (mcl.estimate().pose.translation() - truth.translation()).norm();
      const double spread = mcl.mean_sample_distance(truth.translation());
      std::printf("[ figures ] seed %d %s detection: estimate error %.3f m, mean sample distance %.3f m\n",
                  static_cast<int>(seed), with_detection ? "with" : "without", error, spread);
      (with_detection ? converged_with : converged_without) += error < 0.3 && spread < 0.5;
    }
  }
  EXPECT_EQ(converged_with, 3);
  EXPECT_LT(converged_without, converged_with);
}

// Sensor resetting (DetectionResetting): a filter sure the robot is at
// (3, 2.5) gets a detection at (7, 2) (a kidnapping, or a wrong hypothesis).
struct ResetCase {
  std::shared_ptr<const world::OccupancyGrid> grid = office_grid();
  Mcl mcl;
  DetectionModel model;
  explicit ResetCase(std::uint64_t seed) : mcl(fixed_count_config(2000), grid, seed), model({}, *grid) {
    mcl.initialize_gaussian({3.0, 2.5, 0.0}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  }
  static MclConfig fixed_count_config(std::size_t n) {
    MclConfig c;
    c.kld.enabled = false;
    c.min_particles = c.max_particles = n;
    return c;
  }
  // Weight and count of the particles within 0.6 m of `p`.
  std::pair<double, std::size_t> near(const Eigen::Vector2d& p) const {
    const std::vector<double> w = mcl.weights();
    double weight = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < mcl.size(); ++i)
      if ((mcl.particles().pose(i).translation() - p).norm() < 0.6) weight += w[i], ++count;
    return {weight, count};
  }
};

const Eigen::Matrix2d kSigma15cm = Eigen::Matrix2d::Identity() * 0.0225;

TEST(DetectionResetting, UnexplainedDetectionGivesItsShareToDrawsAtTheDetection) {
  ResetCase c(1);
  const DetectionResetting resetting{0.5, 0.1};
  ASSERT_TRUE(c.mcl.apply_detection(c.model, {0.0, "cam", {7.0, 2.0}, kSigma15cm}, resetting));
  EXPECT_EQ(c.mcl.detection_reset_count(), 1u);
  const auto [weight, count] = c.near({7.0, 2.0});
  EXPECT_NEAR(weight, 0.1, 1e-9);
  EXPECT_GE(count, 195u);  // 200 drawn, a few beyond 0.6 m (4 sigma)
  // The old belief keeps the rest of the weight, and its shape.
  const auto [old_weight, old_count] = c.near({3.0, 2.5});
  EXPECT_NEAR(old_weight, 0.9, 1e-9);
  EXPECT_EQ(old_count, 1800u);
  // Headings uniform: the camera cannot see them.
  double cos_sum = 0.0, sin_sum = 0.0;
  for (std::size_t i = 0; i < c.mcl.size(); ++i)
    if ((c.mcl.particles().pose(i).translation() - Eigen::Vector2d(7.0, 2.0)).norm() < 0.6)
      cos_sum += std::cos(c.mcl.thetas()[i]), sin_sum += std::sin(c.mcl.thetas()[i]);
  EXPECT_LT(std::hypot(cos_sum, sin_sum) / static_cast<double>(count), 0.2);
}

TEST(DetectionResetting, SecondDetectionThereMovesTheBelief) {
  ResetCase c(2);
  const DetectionResetting resetting;
  c.mcl.apply_detection(c.model, {0.0, "cam", {7.0, 2.0}, kSigma15cm}, resetting);
  c.mcl.apply_detection(c.model, {0.0, "cam", {7.0, 2.0}, kSigma15cm}, resetting);
  // The draws explain the second one: no second reset, and they take the belief.
  EXPECT_EQ(c.mcl.detection_reset_count(), 1u);
  EXPECT_GT(c.near({7.0, 2.0}).first, 0.99);
}

TEST(DetectionResetting, ExplainedDetectionDoesNotReset) {
  ResetCase c(3);
  c.mcl.apply_detection(c.model, {0.0, "cam", {3.05, 2.45}, kSigma15cm}, DetectionResetting{});
  EXPECT_EQ(c.mcl.detection_reset_count(), 0u);
  EXPECT_NEAR(c.near({3.0, 2.5}).first, 1.0, 1e-9);
}

TEST(DetectionResetting, DrawsAreWhereTheCameraSawTheRobotAtTheCaptureStamp) {
  // 1 m of odometry straight ahead since the last update; the camera saw the
  // robot at (7, 2) at the latest reading. Particles are kept as of the last
  // update, so a draw moved by that metre (along its own heading) must land
  // at (7, 2), and the draw itself lies on a 1 m ring around it.
  ResetCase c(4);
  c.mcl.on_odometry({0.0, {0.0, 0.0, 0.0}});
  c.mcl.on_odometry({1.0, {1.0, 0.0, 0.0}});
  c.mcl.apply_detection(c.model, {1.0, "cam", {7.0, 2.0}, kSigma15cm}, DetectionResetting{});
  ASSERT_EQ(c.mcl.detection_reset_count(), 1u);
  std::size_t drawn = 0, landed = 0, on_ring = 0;
  for (std::size_t i = 0; i < c.mcl.size(); ++i) {
    const world::Pose2 p = c.mcl.particles().pose(i);
    if ((p.translation() - Eigen::Vector2d(3.0, 2.5)).norm() < 0.6) continue;
    ++drawn;
    landed += (p.compose({1.0, 0.0, 0.0}).translation() - Eigen::Vector2d(7.0, 2.0)).norm() < 0.6;
    on_ring += std::abs((p.translation() - Eigen::Vector2d(7.0, 2.0)).norm() - 1.0) < 0.6;
  }
  EXPECT_EQ(drawn, 200u);
  EXPECT_GE(landed, 195u);
  EXPECT_GE(on_ring, 195u);
  // The estimate still is the old belief (90 % of the weight), moved by the metre.
  EXPECT_NEAR(c.mcl.estimate().pose.x, 4.0, 0.05);
}

TEST(DetectionResetting, InvalidParametersAreRefusedBeforeAnythingChanges) {
  ResetCase c(5);
  const DetectionObservation d{0.0, "cam", {7.0, 2.0}, kSigma15cm};
  EXPECT_THROW(c.mcl.apply_detection(c.model, d, DetectionResetting{0.0, 0.1}), std::invalid_argument);
  EXPECT_THROW(c.mcl.apply_detection(c.model, d, DetectionResetting{0.5, 1.0}), std::invalid_argument);
  EXPECT_EQ(c.mcl.detection_count(), 0u);
  EXPECT_NEAR(c.near({3.0, 2.5}).first, 1.0, 1e-9);
}

// A teammate's sighting (eq. 8 with its belief, Mcl::apply_robot_detection):
// a detector sure it is at (5, 2.5) facing +x sees this robot 2 m ahead,
// at (7, 2.5), while this filter is sure it is at (3, 2.5).
RobotDetection sighting_from_detector_at(const world::Pose2& detector, const world::OccupancyGrid& map) {
  Mcl other(ResetCase::fixed_count_config(500), std::make_shared<const world::OccupancyGrid>(map), 9);
  other.initialize_gaussian(detector, Eigen::Vector3d(1e-4, 1e-4, 1e-4).asDiagonal());
  RelativeObservation o;
  o.position = {2.0, 0.0};
  o.covariance = Eigen::Matrix2d::Identity() * 0.0025;
  DetectionModel floor_of({}, map);
  return {0.0, std::make_shared<const TeamDensity>(TeamDensity::of_detected(other.particles(), world::Pose2(), o,
                                                                            floor_of.outlier_density()))};
}

// A wrong sighting (the robot seen where it is not): the outlier floor keeps
// the belief from collapsing onto it, and resetting hands the sighting only
// its share.
TEST(RobotDetectionResetting, AWrongSightingKeepsTheBeliefAndGivesItsShareOnly) {
  ResetCase c(5);
  const RobotDetection seen = sighting_from_detector_at({5.0, 2.5, 0.0}, *c.grid);
  const DetectionObservation where{0.0, "cam", {7.0, 2.5}, Eigen::Matrix2d::Identity() * 0.01};
  ASSERT_TRUE(c.mcl.apply_robot_detection(seen, where, DetectionResetting{0.5, 0.1}));
  EXPECT_EQ(c.mcl.detection_reset_count(), 1u);
  EXPECT_NEAR(c.near({3.0, 2.5}).first, 0.9, 1e-9);  // the old belief, its shape kept
  EXPECT_NEAR(c.near({7.0, 2.5}).first, 0.1, 1e-9);
  EXPECT_NEAR(c.mcl.estimate().pose.x, 3.0, 0.05);   // still where it was
}

// Without resetting the same sighting changes nothing but the floor's factor.
TEST(RobotDetectionResetting, WithoutResettingAWrongSightingLeavesTheWeights) {
  ResetCase c(6);
  const std::vector<double> before = c.mcl.weights();
  ASSERT_TRUE(c.mcl.weigh(sighting_from_detector_at({5.0, 2.5, 0.0}, *c.grid)).has_value());
  const std::vector<double> after = c.mcl.weights();
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_NEAR(after[i], before[i], 1e-12);
}

// A right one (the detector sees it where it is) is explained: no reset.
TEST(RobotDetectionResetting, ARightSightingIsExplained) {
  ResetCase c(7);
  const RobotDetection seen = sighting_from_detector_at({1.0, 2.5, 0.0}, *c.grid);
  ASSERT_TRUE(c.mcl.apply_robot_detection(seen, {0.0, "cam", {3.0, 2.5}, Eigen::Matrix2d::Identity() * 0.01},
                                          DetectionResetting{}));
  EXPECT_EQ(c.mcl.detection_reset_count(), 0u);
}

}  // namespace
}  // namespace localization
