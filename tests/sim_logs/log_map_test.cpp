// sim::map_from_log (`dsmcl map`): maps from logs with reference poses.

#include "sim/logs/log_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "cdr_writer.h"
#include "log_test_files.h"
#include "mcap_writer.h"
#include "sim/logs/carmen_log.h"
#include "world/input_error.h"
#include "world/map_server.h"

namespace {

// TRUEPOS poses around a scan are interpolated: the robot at x = 1.025
// (halfway between references at x = 0 and 2.05) sees, with its one beam at
// -90 degrees, a wall 2.025 m away.
TEST(LogMap, MapsScansAtInterpolatedTruePoses) {
  const logs_test::TempDir dir;
  const std::string log = dir.write("t.log",
                                    "TRUEPOS 0 0 0 0 0 0 1.0 h 1.0\n"
                                    "FLASER 1 2.025 9 9 0 9 9 0 1.5 h 1.5\n"
                                    "TRUEPOS 2.05 0 0 0 0 0 2.0 h 2.0\n");
  const world::OccupancyGrid g = sim::map_from_log(log, 0.05).grid;
  EXPECT_EQ(g.resolution(), 0.05);
  EXPECT_EQ(g.count(world::OccupancyGrid::kOccupied), 1u);
  EXPECT_TRUE(g.is_occupied({1.025, -2.025}));
  EXPECT_TRUE(g.is_free({1.025, -1.0}));
  EXPECT_EQ(g.count(world::OccupancyGrid::kFree), 41u);  // the robot's cell and 40 below it
}

// The same from a ROS 2 bag: its PoseStamped topic is the reference.
TEST(LogMap, MapsARos2BagsScansAtItsReferencePoses) {
  const logs_test::TempDir dir;
  const std::vector<mcap_test::Channel> channels = {{1, "/tf", "tf2_msgs/msg/TFMessage"},
                                                    {2, "/scan", "sensor_msgs/msg/LaserScan"},
                                                    {3, "/ground_truth", "geometry_msgs/msg/PoseStamped"}};
  const std::uint64_t s = 1000000000;
  const std::string bag = dir.write(
      "t.mcap", mcap_test::make_mcap(channels, {{{1, s, cdr_test::tf_message({{1.0, "odom", "base_link", 0, 0, 0}})},
                                                 {3, s, cdr_test::pose_stamped(1.0, 0, 0, 0, false)},
                                                 {2, s + s / 2, cdr_test::laser_scan(1.5, "base_link", {2.025f}, false,
                                                                                     static_cast<float>(-M_PI / 2))},
                                                 {1, 2 * s, cdr_test::tf_message({{2.0, "odom", "base_link", 2, 0, 0}})},
                                                 {3, 2 * s, cdr_test::pose_stamped(2.0, 2.05, 0, 0, false)}}}));
  const sim::LogMap map = sim::map_from_log(bag, 0.05);
  EXPECT_EQ(map.posed, 1u);
  EXPECT_EQ(map.references, 2u);
  EXPECT_EQ(map.grid.count(world::OccupancyGrid::kOccupied), 1u);
  EXPECT_TRUE(map.grid.is_occupied({1.025, -2.025}));
  EXPECT_EQ(map.grid.count(world::OccupancyGrid::kFree), 41u);
}

// Two scans whose stamps the stamp rule made equal (the second went back in
// time) each keep their own reference pose.
TEST(LogMap, ScansWithRepeatedStampsKeepTheirOwnPoses) {
  const logs_test::TempDir dir;
  const std::string log = dir.write("c.log",
                                    "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                                    "FLASER 1 1.025 0.025 0 0 0.025 0 0 2.0 h 2.0\n"
                                    "ODOM 0.025 0 0 0 0 0 0 h 0\n"
                                    "ODOM 1 0 0 0 0 0 1.9 h 1.9\n"
                                    "FLASER 1 1.025 1.025 0 0 1.025 0 0 1.9 h 1.9\n"
                                    "ODOM 1.025 0 0 0 0 0 0 h 0\n");
  const world::OccupancyGrid g = sim::map_from_log(log, 0.05).grid;
  EXPECT_EQ(g.count(world::OccupancyGrid::kOccupied), 2u);
  EXPECT_TRUE(g.is_occupied({0.025, -1.025}));
  EXPECT_TRUE(g.is_occupied({1.025, -1.025}));
}

TEST(LogMap, LogsWithoutReferencePosesAreInputErrors) {
  const logs_test::TempDir dir;
  const std::string raw = dir.write("raw.log", "ODOM 0 0 0 0 0 0 1.0 h 1.0\nFLASER 1 2 1 0 0 0 0 0 1.5 h 1.5\n");
  EXPECT_THROW(sim::map_from_log(raw, 0.05), world::InputError);
  EXPECT_THROW(sim::map_from_log(dir.write("x.bag", "#ROSBAG V2.0\n"), 0.05), world::InputError);
  EXPECT_THROW(sim::map_from_log(raw, 0.0), world::InputError);
}

// The Intel lab from its 910 scans at their corrected poses.
TEST(LogMap, IntelMapIsSane) {
  const logs_test::TempDir dir;
  const std::string log = logs_test::shared_data("intel_lab/intel-corrected.log");
  const world::OccupancyGrid g = sim::map_from_log(log, 0.05).grid;
  const double occupied = static_cast<double>(g.count(world::OccupancyGrid::kOccupied));
  const double free = static_cast<double>(g.count(world::OccupancyGrid::kFree));
  // The building is about 38 m x 36 m (plus the 1 m margin and a few
  // returns through windows); walls are a small share of what was seen.
  EXPECT_NEAR(g.width() * g.resolution(), 40.7, 2.0);
  EXPECT_NEAR(g.height() * g.resolution(), 38.0, 2.0);
  EXPECT_GT(occupied / (occupied + free), 0.04);
  EXPECT_LT(occupied / (occupied + free), 0.10);
  // Every reference pose lies inside the map, and nearly all on free cells.
  const sim::CarmenLogPlayer player(log);
  std::size_t poses = 0, on_free = 0;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
  for (const auto& m : player.measurements()) {
    if (const auto* t = std::get_if<world::GroundTruth>(&m)) {
      const world::CellIndex c = g.cell_of(t->pose.translation());
      EXPECT_TRUE(g.in_bounds(c.col, c.row));
      ++poses;
      on_free += g.is_free(t->pose.translation());
      lo = lo.cwiseMin(t->pose.translation());
      hi = hi.cwiseMax(t->pose.translation());
    }
  }
  EXPECT_EQ(poses, 910u);
  EXPECT_GT(static_cast<double>(on_free) / poses, 0.98);
  // The trajectory spans most of the map (no far-flung free space).
  EXPECT_GT(hi.x() - lo.x(), 0.6 * g.width() * g.resolution());
  EXPECT_GT(hi.y() - lo.y(), 0.6 * g.height() * g.resolution());
}

}  // namespace
