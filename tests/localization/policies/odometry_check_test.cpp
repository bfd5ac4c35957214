#include "localization/policies/odometry_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "office_driver.h"

namespace localization {
namespace {

TEST(OdometryCheck, RecentLevelIsAMovingAverageFromTheFirstUpdate) {
  OdometryCheck check(OdometryCheckParams{}, OdometryMotionParams{}, 1.0, 1);
  EXPECT_FALSE(check.recent().has_value());
  check.shift_recent(5.0);  // nothing to carry yet
  EXPECT_FALSE(check.recent().has_value());
  check.record(-1.0);
  EXPECT_EQ(*check.recent(), -1.0);
  check.record(-2.0);
  EXPECT_NEAR(*check.recent(), -1.1, 1e-15);  // -1 + 0.1 (-2 - -1)
  check.shift_recent(0.5);
  EXPECT_NEAR(*check.recent(), -0.6, 1e-15);
  check.restart();
  EXPECT_FALSE(check.recent().has_value());
}

// A noiseless scan of the office from a pose: searched for from 0.2 m and
// 0.05 rad away, the match comes back to within about a map cell (5 cm: the
// field reads end points by cell) and its finest turn.
TEST(OdometryCheck, ScanMatchFindsThePoseTheScanWasTakenFrom) {
  const auto grid = localization_test::office_grid();
  const world::Pose2 truth(7.0, 2.0, 0.1);
  localization_test::DriverOptions o;
  o.range_stddev = 0.0;
  localization_test::OfficeDriver d(grid, {truth.translation(), truth.translation() + Eigen::Vector2d(std::cos(truth.theta), std::sin(truth.theta))}, 0, o, 1);
  const world::LaserScan scan = d.scan();
  MclConfig c;
  const std::unique_ptr<LaserModel> laser = make_laser_model(c, grid, nullptr);
  const LaserReading r = laser->read(scan);
  const world::Pose2 found =
      OdometryCheck::match_scan(*laser, r, Field::kDefault, world::Pose2(7.2, 2.0, 0.15), 0.4, 0.2);
  EXPECT_LT((found.translation() - d.truth().translation()).norm(), 0.08);
  EXPECT_NEAR(found.theta, d.truth().theta, 0.01);
}

}  // namespace
}  // namespace localization
