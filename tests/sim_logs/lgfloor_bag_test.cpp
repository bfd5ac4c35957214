// The bag reader and player on the shipped UoB bag, against the oracle in
// ../shared/DEPENDENCIES.md and the figures in uob_lgfloor/README.md.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include "log_test_files.h"
#include "matchers.h"
#include "sim/logs/ros_bag.h"
#include "sim/logs/ros_bag_player.h"

namespace {

using testing_util::PoseNear;

const std::string kBag = logs_test::shared_data("uob_lgfloor/lgfloor2.bag");

TEST(LgfloorBag, MessagesPerTopic) {
  const sim::RosBag bag = sim::RosBag::read_file(kBag);
  EXPECT_EQ(bag.connections().size(), 3u);
  EXPECT_EQ(bag.chunks().uncompressed, 6u);
  std::map<std::string, std::size_t> per_topic;
  for (const auto& m : bag.messages()) ++per_topic[bag.connection_of(m).topic];
  EXPECT_EQ(per_topic["/base_scan"], 1640u);
  EXPECT_EQ(per_topic["/tf"], 3263u);
  EXPECT_EQ(bag.connections().at(2).type, "sensor_msgs/LaserScan");
  EXPECT_EQ(bag.connections().at(1).callerid, "/p2os");
}

TEST(LgfloorBag, PlayerMatchesTheOracle) {
  sim::RosBagOptions raw;  // the bag's own readings only
  raw.interpolate_odometry = false;
  const sim::RosBagPlayer p(kBag, raw);
  EXPECT_EQ(p.stats().scans, 1640u);
  EXPECT_EQ(p.stats().tf_messages, 3263u);
  EXPECT_EQ(p.stats().odometry, 1631u);  // /odom -> /base_link transforms
  EXPECT_TRUE(p.stats().laser_offset_from_tf);
  EXPECT_THAT(p.laser_offset(), PoseNear(world::Pose2(0.135, 0.0, 0.0), 1e-9));
  EXPECT_EQ(p.stats().record_time_steps_back, 1u);  // README: in record order, time goes back once

  std::vector<world::OdometryReading> odometry;
  std::vector<world::LaserScan> scans;
  double last = 0.0;
  for (const auto& m : p.measurements()) {
    EXPECT_GE(world::stamp_of(m), last);
    last = world::stamp_of(m);
    if (const auto* o = std::get_if<world::OdometryReading>(&m)) odometry.push_back(*o);
    if (const auto* s = std::get_if<world::LaserScan>(&m)) scans.push_back(*s);
  }
  ASSERT_EQ(odometry.size(), 1631u);
  EXPECT_NEAR(odometry.front().pose.x, -1.5770, 5e-5);
  EXPECT_NEAR(odometry.front().pose.y, -7.4150, 5e-5);
  EXPECT_NEAR(odometry.back().pose.x, -7.9080, 5e-5);
  EXPECT_NEAR(odometry.back().pose.y, -8.5900, 5e-5);
  ASSERT_EQ(scans.size(), 1640u);
  EXPECT_NEAR(scans[0].angle_min, -1.570796, 1e-6);
  EXPECT_NEAR(scans[0].angle_increment, 0.00613592, 1e-8);
  EXPECT_EQ(scans[0].ranges.size(), 512u);
  EXPECT_NEAR(scans[0].range_max, 5.6, 1e-6);
  // README: about 163 s from the first to the last message.
  EXPECT_NEAR(last - world::stamp_of(p.measurements().front()), 163.4, 0.5);
  // README: on average 215 of 512 readings have no return.
  std::size_t no_return = 0;
  for (const auto& s : scans)
    for (float r : s.ranges) no_return += r >= s.range_max;
  EXPECT_NEAR(static_cast<double>(no_return) / scans.size(), 215.0, 1.0);
}

// By default every scan between two odometry readings gets one at its stamp:
// on this bag all but the last scan (the odometry ends 0.06 s before it).
TEST(LgfloorBag, OdometryIsInterpolatedAtScanStamps) {
  const sim::RosBagPlayer p(kBag);
  EXPECT_EQ(p.stats().odometry, 1631u);
  EXPECT_EQ(p.stats().odometry_interpolated, 1639u);
  EXPECT_EQ(p.measurements().size(), 1631u + 1639u + 1640u);
  EXPECT_TRUE(std::holds_alternative<world::LaserScan>(p.measurements().back()));
}

}  // namespace
