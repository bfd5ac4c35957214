// The ROS 2 bag player on handmade bags: an MCAP file, the same drive in an
// SQLite3 .db3 and in a bag folder, and the ROS 1 player's stream from the
// same drive in a ROS 1 bag (one set of rules, bag_stream.h); topics picked
// by type, reference poses, --list's text.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "bag_writer.h"
#include "cdr_writer.h"
#include "input_error_of.h"
#include "log_test_files.h"
#include "matchers.h"
#include "mcap_writer.h"
#include "sim/logs/bag_info.h"
#include "sim/logs/mcap_summary.h"
#include "sim/logs/ros2_bag_player.h"
#include "sim/logs/ros_bag_player.h"

namespace {

using testing::HasSubstr;
using testing_util::input_error_of;
using testing_util::PoseNear;

constexpr std::uint64_t kNs = 1000000000ull;

const std::vector<mcap_test::Channel> kChannels = {{1, "/tf_static", "tf2_msgs/msg/TFMessage"},
                                                   {2, "/tf", "tf2_msgs/msg/TFMessage"},
                                                   {3, "/scan", "sensor_msgs/msg/LaserScan"},
                                                   {4, "/ground_truth", "geometry_msgs/msg/PoseStamped"}};

// 30 steps 0.1 s apart from 100 s: odom -> base_link on /tf (big-endian CDR,
// as a big-endian robot would write it), a scan 0.05 s later, a reference
// pose every tenth step; the laser's mounting once on /tf_static. The same
// drive as ROS 1 messages in `ros1` when asked.
std::vector<mcap_test::Message> drive(std::vector<bag_test::Message>* ros1 = nullptr) {
  std::vector<mcap_test::Message> m;
  const auto at = [](double t) { return static_cast<std::uint64_t>(t * kNs + 0.5); };
  m.push_back({1, at(99.9), cdr_test::tf_message({{99.9, "base_link", "laser", 0.135, 0.0, 0.0}})});
  if (ros1) ros1->push_back({0, 99.9, bag_test::tf_message({{99.9, "/base_link", "/laser", 0.135, 0.0, 0.0}})});
  for (int k = 0; k < 30; ++k) {
    const double t = 100.0 + 0.1 * k, x = 1.0 + 0.02 * k;
    m.push_back({2, at(t), cdr_test::tf_message({{t, "odom", "base_link", x, 2.0, 0.01 * k}}, true)});
    m.push_back({3, at(t + 0.05), cdr_test::laser_scan(t + 0.05, "laser", {1.0f, 2.0f, 9.0f})});
    if (k % 10 == 0) m.push_back({4, at(t), cdr_test::pose_stamped(t, x + 3, 4.0, 0.01 * k, false)});
    if (ros1) {
      ros1->push_back({0, t, bag_test::tf_message({{t, "/odom", "/base_link", x, 2.0, 0.01 * k}})});
      ros1->push_back({1, t + 0.05, bag_test::laser_scan(t + 0.05, "/laser", {1.0f, 2.0f, 9.0f})});
    }
  }
  return m;
}

std::string drive_mcap() {
  const auto m = drive();
  return mcap_test::make_mcap(kChannels, {std::vector<mcap_test::Message>(m.begin(), m.begin() + 40),
                                          std::vector<mcap_test::Message>(m.begin() + 40, m.end())});
}

// The drive as rosbag2's SQLite3 storage: tables topics and messages.
void write_db3(const std::string& path, const std::vector<mcap_test::Message>& messages) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "BEGIN; CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, serialization_format TEXT,"
                         " offered_qos_profiles TEXT); CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER,"
                         " timestamp INTEGER, data BLOB);",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  for (const auto& c : kChannels) {
    const std::string sql = "INSERT INTO topics VALUES (" + std::to_string(c.id) + ", '" + c.topic + "', '" + c.type +
                            "', 'cdr', '')";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  }
  sqlite3_stmt* st = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)", -1, &st, nullptr),
            SQLITE_OK);
  for (const auto& m : messages) {
    sqlite3_bind_int(st, 1, m.channel);
    sqlite3_bind_int64(st, 2, static_cast<sqlite3_int64>(m.log_time));
    sqlite3_bind_blob(st, 3, m.data.data(), static_cast<int>(m.data.size()), SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(st), SQLITE_DONE);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  ASSERT_EQ(sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
}

TEST(Ros2BagPlayer, McapDriveByTypeWithReferencePoses) {
  const logs_test::TempDir dir;
  const sim::Ros2BagPlayer p(dir.write("drive.mcap", drive_mcap()));
  EXPECT_EQ(p.scan_topic(), "/scan");
  EXPECT_EQ(p.odometry_topic(), "");  // no Odometry topic: /tf
  EXPECT_EQ(p.reference_topic(), "/ground_truth");
  EXPECT_EQ(p.stats().scans, 30u);
  EXPECT_EQ(p.stats().odometry, 30u);
  EXPECT_EQ(p.stats().reference_poses, 3u);
  EXPECT_EQ(p.stats().odometry_interpolated, 29u);
  EXPECT_TRUE(p.stats().laser_offset_from_tf);
  EXPECT_THAT(p.laser_offset(), PoseNear(world::Pose2(0.135, 0, 0), 1e-12));
  EXPECT_EQ(p.chunks().zstd, 2u);
  std::size_t truths = 0;
  for (const auto& m : p.measurements())
    if (const auto* gt = std::get_if<world::GroundTruth>(&m); gt && truths++ == 1) {
      EXPECT_NEAR(gt->stamp, 101.0, 1e-9);
      EXPECT_THAT(gt->pose, PoseNear(world::Pose2(4.2, 4.0, 0.1), 1e-9));
    }
  const auto first_scan = std::find_if(p.measurements().begin(), p.measurements().end(), [](const world::Measurement& m) {
    return std::holds_alternative<world::LaserScan>(m);
  });
  ASSERT_NE(first_scan, p.measurements().end());
  const auto& scan = std::get<world::LaserScan>(*first_scan);
  EXPECT_THAT(scan.ranges, testing::ElementsAre(1.0f, 2.0f, 5.0f));  // 9 m: beyond range_max
  EXPECT_EQ(p.description(), "ros2 bag: drive.mcap (/scan)");
}

TEST(Ros2BagPlayer, TheRos1PlayersStreamFromTheSameDrive) {
  const logs_test::TempDir dir;
  std::vector<bag_test::Message> ros1;
  drive(&ros1);
  const std::string bag = dir.write("drive.bag", bag_test::make_bag({{0, "/tf", "tf/tfMessage"},
                                                                     {1, "/scan", "sensor_msgs/LaserScan"}}, {ros1}));
  sim::RosBagOptions o1;
  o1.scan_topic = "/scan";
  const sim::RosBagPlayer one(bag, o1);
  sim::Ros2BagOptions o2;
  o2.reference_topic = "/none";  // the ROS 1 bag has no reference poses
  const sim::Ros2BagPlayer two(dir.write("drive.mcap", drive_mcap()), o2);
  const auto& a = one.measurements();
  const auto& b = two.measurements();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].index(), b[i].index()) << i;
    EXPECT_EQ(world::stamp_of(a[i]), world::stamp_of(b[i])) << i;  // the same bits
    if (const auto* od = std::get_if<world::OdometryReading>(&a[i])) {
      const auto& od2 = std::get<world::OdometryReading>(b[i]);
      EXPECT_EQ(od->pose.x, od2.pose.x);
      EXPECT_EQ(od->pose.theta, od2.pose.theta);
    }
  }
}

TEST(Ros2BagPlayer, Db3AndBagFoldersGiveTheMcapStream) {
  const logs_test::TempDir dir;
  const sim::Ros2BagPlayer mcap(dir.write("drive.mcap", drive_mcap()));
  const std::string db3 = dir.write("drive.db3", "");
  std::filesystem::remove(db3);
  write_db3(db3, drive());
  const sim::Ros2BagPlayer sqlite(db3);
  const std::string folder = std::filesystem::path(db3).parent_path() / "bag";
  std::filesystem::create_directories(folder);
  std::filesystem::copy_file(db3, folder + "/bag_0.db3");
  std::ofstream(folder + "/metadata.yaml") << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
                                              "  relative_file_paths:\n    - bag_0.db3\n";
  const sim::Ros2BagPlayer in_folder(folder);
  for (const sim::Ros2BagPlayer* p : {&sqlite, &in_folder}) {
    ASSERT_EQ(p->measurements().size(), mcap.measurements().size());
    for (std::size_t i = 0; i < mcap.measurements().size(); ++i)
      EXPECT_EQ(world::stamp_of(p->measurements()[i]), world::stamp_of(mcap.measurements()[i]));
  }
  EXPECT_TRUE(sim::Ros2Bag::is_ros2_bag(folder));
  std::ofstream(folder + "/metadata.yaml") << "rosbag2_bagfile_information:\n  storage_identifier: rosbag_v2\n"
                                              "  relative_file_paths: [bag_0.db3]\n";
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer{folder}; }), HasSubstr("expected mcap or sqlite3, got 'rosbag_v2'"));
}

TEST(Ros2BagPlayer, SeveralTopicsOfATypeNeedAName) {
  const logs_test::TempDir dir;
  auto channels = kChannels;
  channels.push_back({5, "/scan_rear", "sensor_msgs/msg/LaserScan"});
  auto m = drive();
  m.push_back({5, 101 * kNs, cdr_test::laser_scan(101.0, "rear", {1.0f})});
  const std::string path = dir.write("two.mcap", mcap_test::make_mcap(channels, {m}));
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer{path}; }),
              HasSubstr("'scan_topic': expected one sensor_msgs/LaserScan topic, found 2 (/scan, /scan_rear): choose one "
                        "with --topic scan=NAME"));
  const sim::Ros2BagOptions o = sim::load_ros2_bag_options(world::YamlNode::load_string("scan_topic: /scan_rear\n", "o"));
  EXPECT_EQ(sim::Ros2BagPlayer(path, o).stats().scans, 1u);
}

TEST(Ros2BagPlayer, OnlyCdr) {
  const logs_test::TempDir dir;
  auto channels = kChannels;
  channels[2].encoding = "json";
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer{dir.write("j.mcap", mcap_test::make_mcap(channels, {drive()}))}; }),
              HasSubstr("'/scan': expected CDR messages (serialization format cdr), got 'json'"));
}

TEST(BagInfo, TopicsTypesCountsRates) {
  const logs_test::TempDir dir;
  const std::string info = sim::bag_info(dir.write("drive.mcap", drive_mcap()));
  EXPECT_THAT(info, HasSubstr("Storage id:        mcap\n"));
  EXPECT_THAT(info, HasSubstr("Messages:          64\n"));
  EXPECT_THAT(info, HasSubstr("Topic: /scan | Type: sensor_msgs/msg/LaserScan | Count: 30 | Rate: 10.00 Hz | "
                              "Serialization Format: cdr\n"));
  EXPECT_THAT(info, HasSubstr("Topic: /tf_static | Type: tf2_msgs/msg/TFMessage | Count: 1 | Rate: - |"));
  EXPECT_THAT(info, HasSubstr("Duration:          3.050 s\n"));  // 99.9 to the last scan at 102.95
}

// The summary and message indexes list what reading every message does;
// without them (or with messages outside chunks) the file is read whole.
TEST(BagInfo, FromTheSummaryAsFromEveryMessage) {
  const logs_test::TempDir dir;
  const std::string with = dir.write("with.mcap", drive_mcap());
  ASSERT_TRUE(sim::read_mcap_summary(with).has_value());
  EXPECT_EQ(sim::read_mcap_summary(with)->at(2).count, 30u);
  EXPECT_EQ(sim::bag_info(with), sim::bag_info_read_whole(with));
  mcap_test::Options o;
  o.summary = false;
  const std::string without = dir.write("without.mcap", mcap_test::make_mcap(kChannels, {drive()}, o));
  EXPECT_FALSE(sim::read_mcap_summary(without).has_value());
  EXPECT_THAT(sim::bag_info(without), HasSubstr("Messages:          64\n"));
  // A damaged summary is an error of its own, named by offset.
  std::string damaged = drive_mcap();
  std::uint64_t summary_start;
  std::memcpy(&summary_start, damaged.data() + damaged.size() - 8 - 20, 8);  // the footer's first field
  damaged[summary_start + 20] ^= 1;
  EXPECT_THAT(input_error_of([&] { sim::read_mcap_summary(dir.write("d.mcap", damaged)); }),
              HasSubstr("d.mcap: 'offset " + std::to_string(summary_start) + "': expected the summary's CRC32 to match"));
}

}  // namespace
