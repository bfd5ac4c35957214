// The CARMEN player on the shipped Intel Research Lab log, against the
// figures in ../shared/data/real/intel_lab/README.md.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "log_test_files.h"
#include "sim/logs/carmen_log.h"

namespace {

class IntelLog : public ::testing::Test {
 protected:
  // Read once for the whole suite (about 0.1 s).
  static void SetUpTestSuite() { player_ = new sim::CarmenLogPlayer(logs_test::shared_data("intel_lab/intel-corrected.log")); }
  static void TearDownTestSuite() {
    delete player_;
    player_ = nullptr;
  }
  static sim::CarmenLogPlayer* player_;
};
sim::CarmenLogPlayer* IntelLog::player_ = nullptr;

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size()))];
}

TEST_F(IntelLog, RecordCountsMatchTheReadme) {
  const sim::CarmenLogStats& s = player_->stats();
  EXPECT_TRUE(s.corrected_layout);  // auto-detected
  EXPECT_EQ(s.comments, 2u);
  EXPECT_EQ(s.params, 2u);
  EXPECT_EQ(s.front_scans, 910u);
  EXPECT_EQ(s.odometry_lines, 14541u);
  EXPECT_EQ(s.odometry_resets, 910u);
  EXPECT_EQ(s.other_records, 910u);  // NEFF
  EXPECT_EQ(s.corrupt_lines, 0u);
  EXPECT_EQ(s.rear_scans + s.robot_laser_scans + s.true_poses + s.camera_lines, 0u);
  std::size_t odometry = 0, truth = 0, scans = 0;
  for (const auto& m : player_->measurements()) {
    odometry += std::holds_alternative<world::OdometryReading>(m);
    truth += std::holds_alternative<world::GroundTruth>(m);
    scans += std::holds_alternative<world::LaserScan>(m);
  }
  EXPECT_EQ(odometry, 14541u - 910u);
  EXPECT_EQ(truth, 910u);
  EXPECT_EQ(scans, 910u);
}

TEST_F(IntelLog, StampsNeverDecreaseAndOnlyTheFourBackwardScansMove) {
  EXPECT_EQ(player_->stats().scan_stamps_adjusted, 4u);  // README: 4 FLASER stamps go backwards
  double last = -1.0, first_scan = -1.0, last_scan = -1.0;
  for (const auto& m : player_->measurements()) {
    EXPECT_GE(world::stamp_of(m), last);
    last = world::stamp_of(m);
    if (std::holds_alternative<world::LaserScan>(m)) {
      if (first_scan < 0) first_scan = last;
      last_scan = last;
    }
  }
  EXPECT_NEAR(first_scan, 32.9068, 1e-9);
  EXPECT_NEAR(last_scan, 2683.77, 0.005);
  // Odometry jitter is clamped, counted, and leaves the scans alone.
  EXPECT_GT(player_->stats().stamps_adjusted, 4u);
}

TEST_F(IntelLog, ScansHaveTheCarmenGeometry) {
  for (const auto& m : player_->measurements()) {
    if (const auto* s = std::get_if<world::LaserScan>(&m)) {
      ASSERT_EQ(s->ranges.size(), 180u);
      EXPECT_NEAR(s->angle_min, -M_PI / 2, 1e-12);
      EXPECT_NEAR(s->angle_increment, M_PI / 180, 1e-12);
      EXPECT_EQ(s->sensor_pose.x, 0.0);  // robot_frontlaser_offset 0.0
      EXPECT_EQ(s->range_max, 80.0);
      EXPECT_GE(*std::min_element(s->ranges.begin(), s->ranges.end()), 0.23f);
    }
  }
}

// README: rebuilt odometry increments agree with the corrected scan-to-scan
// motion within a median of 5.3 cm and 2.6° (p95 13 cm, 7.2°); dead
// reckoning ends 61.8 m off after 508 m.
TEST_F(IntelLog, RebuiltOdometryAgreesWithTheCorrectedMotion) {
  std::vector<world::Pose2> odom_at_scan, truth_at_scan;
  std::optional<world::Pose2> odom, previous_odom;
  double path = 0.0;
  for (const auto& m : player_->measurements()) {
    if (const auto* o = std::get_if<world::OdometryReading>(&m)) {
      if (odom) path += odom->between(o->pose).translation().norm();
      odom = o->pose;
    }
    if (const auto* g = std::get_if<world::GroundTruth>(&m)) truth_at_scan.push_back(g->pose);
    if (std::holds_alternative<world::LaserScan>(m)) odom_at_scan.push_back(*odom);
  }
  ASSERT_EQ(odom_at_scan.size(), 910u);
  std::vector<double> translation_cm, rotation_deg;
  for (std::size_t i = 1; i < odom_at_scan.size(); ++i) {
    const world::Pose2 d_odom = odom_at_scan[i - 1].between(odom_at_scan[i]);
    const world::Pose2 d_truth = truth_at_scan[i - 1].between(truth_at_scan[i]);
    translation_cm.push_back(100.0 * (d_odom.translation() - d_truth.translation()).norm());
    rotation_deg.push_back(std::abs(world::angle_difference(d_odom.theta, d_truth.theta)) * 180.0 / M_PI);
  }
  EXPECT_NEAR(percentile(translation_cm, 0.5), 5.3, 0.1);
  EXPECT_NEAR(percentile(rotation_deg, 0.5), 2.6, 0.1);
  EXPECT_NEAR(percentile(translation_cm, 0.95), 13.0, 0.3);
  EXPECT_NEAR(percentile(rotation_deg, 0.95), 7.2, 0.2);
  EXPECT_NEAR(path, 508.0, 1.0);
  // Dead reckoning from the first scan's reference pose.
  const world::Pose2 align = truth_at_scan.front().compose(odom_at_scan.front().inverse());
  const world::Pose2 end = align.compose(odom_at_scan.back());
  EXPECT_NEAR((end.translation() - truth_at_scan.back().translation()).norm(), 61.8, 0.1);
}

}  // namespace
