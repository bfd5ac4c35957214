// The ROS 1 bag reader and player on small handmade bags.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "bag_writer.h"
#include "log_test_files.h"
#include "matchers.h"
#include "sim/logs/ros_bag.h"
#include "sim/logs/ros_bag_player.h"
#include "sim/logs/ros_messages.h"
#include "world/input_error.h"

namespace {

using namespace bag_test;
using testing_util::PoseNear;

const std::vector<Connection> kConnections = {
    {0, "/tf", "tf/tfMessage"}, {1, "/base_scan", "sensor_msgs/LaserScan"}, {2, "/odom", "nav_msgs/Odometry"}};

// Two chunks; in the second, the scan was recorded before the odometry that is older by header stamp.
std::vector<std::vector<Message>> tf_messages() {
  return {{{0, 100.05, tf_message({{100.0, "/base_link", "/laser", 0.135, 0.0, 0.0}})},
           {0, 100.06, tf_message({{100.0, "/odom", "/base_link", 1.0, 2.0, 0.5}})},
           {1, 100.11, laser_scan(100.1, "laser", {1.0f, 2.0f, 9.0f, 0.05f, std::nanf("")})}},
          {{1, 100.21, laser_scan(100.2, "laser", {1.0f, 1.0f, 1.0f, 1.0f, 1.0f})},
           {0, 100.19, tf_message({{100.15, "/odom", "/base_link", 1.5, 2.0, 0.5}})}}};
}

TEST(RosBag, ReadsConnectionsAndMessagesInFileOrder) {
  const sim::RosBag bag = sim::RosBag::read_bytes(make_bag({kConnections[0], kConnections[1]}, tf_messages()), "t.bag");
  ASSERT_EQ(bag.connections().size(), 2u);
  EXPECT_EQ(bag.connections().at(1).topic, "/base_scan");
  EXPECT_EQ(bag.connections().at(1).type, "sensor_msgs/LaserScan");
  EXPECT_EQ(bag.connections().at(0).callerid, "/test");
  ASSERT_EQ(bag.messages().size(), 5u);
  EXPECT_NEAR(bag.messages()[4].record_time, 100.19, 1e-9);
  EXPECT_EQ(bag.chunks().uncompressed, 2u);
}

TEST(RosBagPlayer, ScansAndOdometryFromTfInStampOrder) {
  const logs_test::TempDir dir;
  const std::string path = dir.write("t.bag", make_bag({kConnections[0], kConnections[1]}, tf_messages()));
  const sim::RosBagPlayer p(path);
  EXPECT_EQ(p.stats().scans, 2u);
  EXPECT_EQ(p.stats().odometry, 2u);
  EXPECT_EQ(p.stats().tf_messages, 3u);
  EXPECT_TRUE(p.stats().laser_offset_from_tf);
  EXPECT_EQ(p.stats().record_time_steps_back, 1u);
  EXPECT_EQ(p.stats().reordered, 1u);
  EXPECT_THAT(p.laser_offset(), PoseNear(world::Pose2(0.135, 0, 0), 1e-12));
  EXPECT_EQ(p.stats().odometry_interpolated, 1u);
  const auto& s = p.measurements();
  ASSERT_EQ(s.size(), 5u);
  // 100.0 odometry, 100.1 interpolated odometry, 100.1 scan, 100.15 odometry,
  // 100.2 scan (after the last odometry: nothing to interpolate from).
  EXPECT_THAT(std::get<world::OdometryReading>(s[0]).pose, PoseNear(world::Pose2(1.0, 2.0, 0.5), 1e-12));
  EXPECT_NEAR(std::get<world::OdometryReading>(s[1]).stamp, 100.1, 1e-9);
  EXPECT_THAT(std::get<world::OdometryReading>(s[1]).pose, PoseNear(world::Pose2(1.0 + 0.5 * 0.1 / 0.15, 2.0, 0.5), 1e-6));
  const auto& scan = std::get<world::LaserScan>(s[2]);
  EXPECT_NEAR(scan.stamp, 100.1, 1e-9);
  EXPECT_FLOAT_EQ(static_cast<float>(scan.angle_min), -1.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(scan.angle_increment), 0.5f);
  // 9 m > range_max, 0.05 m < range_min and NaN are "no return" (range_max).
  EXPECT_THAT(scan.ranges, testing::ElementsAre(1.0f, 2.0f, 5.0f, 5.0f, 5.0f));
  EXPECT_THAT(scan.sensor_pose, PoseNear(world::Pose2(0.135, 0, 0), 1e-12));
  EXPECT_NEAR(std::get<world::OdometryReading>(s[3]).stamp, 100.15, 1e-9);
  EXPECT_TRUE(std::holds_alternative<world::LaserScan>(s[4]));
  EXPECT_EQ(p.description(), "rosbag: t.bag (/base_scan)");
}

// Reference poses only from a topic named (reference_topic): a ROS 1 bag's
// PoseStamped topic may be anything, amcl's estimate among them.
TEST(RosBagPlayer, ReferencePosesFromANamedTopic) {
  const logs_test::TempDir dir;
  auto chunks = tf_messages();
  chunks.back().push_back({3, 100.2, pose_stamped(100.2, 4.0, 5.0, 0.25)});
  const std::string path = dir.write(
      "t.bag", make_bag({kConnections[0], kConnections[1], {3, "/truth", "geometry_msgs/PoseStamped"}}, chunks));
  EXPECT_EQ(sim::RosBagPlayer(path).stats().reference_poses, 0u);
  sim::RosBagOptions o;
  o.reference_topic = "/truth";
  const sim::RosBagPlayer p(path, o);
  EXPECT_EQ(p.stats().reference_poses, 1u);
  EXPECT_EQ(p.stats().odometry, 2u);
  const auto& last = p.measurements().back();
  const auto* truth = std::get_if<world::GroundTruth>(&p.measurements()[p.measurements().size() - 2]);
  ASSERT_NE(truth, nullptr);  // before the scan of its stamp
  EXPECT_TRUE(std::holds_alternative<world::LaserScan>(last));
  EXPECT_THAT(truth->pose, PoseNear(world::Pose2(4.0, 5.0, 0.25), 1e-12));
}

// A turning ramp through theta = +-pi: odometry every 0.1 s, scans in between.
std::string odometry_ramp_bag() {
  std::vector<Message> m;
  for (int k = 0; k <= 3; ++k) {
    const double t = 10.0 + 0.1 * k;
    m.push_back({0, t + 0.01, tf_message({{t, "odom", "base_link", 1.0 * k, -0.5 * k, 2.9 + 0.2 * k}})});
  }
  m.push_back({1, 10.06, laser_scan(10.025, "laser", {1.0f})});  // a quarter into the first step
  m.push_back({1, 10.16, laser_scan(10.1, "laser", {1.0f})});    // on a reading: nothing added
  m.push_back({1, 10.19, laser_scan(10.18, "laser", {1.0f})});   // 80% into the second step: 3.1 -> 3.3 - 2 pi
  m.push_back({1, 10.31, laser_scan(10.3, "laser", {1.0f})});    // on the last reading
  m.push_back({1, 10.41, laser_scan(10.4, "laser", {1.0f})});    // after it: no extrapolation
  return make_bag({kConnections[0], kConnections[1]}, {m});
}

TEST(RosBagPlayer, InterpolatesOdometryAtScanStampsAlongTheShorterArc) {
  const logs_test::TempDir dir;
  const std::string path = dir.write("ramp.bag", odometry_ramp_bag());
  const sim::RosBagPlayer p(path);
  EXPECT_EQ(p.stats().odometry, 4u);
  EXPECT_EQ(p.stats().odometry_interpolated, 2u);
  // The odometry reading right before each scan, or none (another scan).
  std::vector<std::optional<world::OdometryReading>> before_scan;
  const auto& s = p.measurements();
  for (std::size_t i = 1; i < s.size(); ++i)
    if (std::holds_alternative<world::LaserScan>(s[i])) {
      const auto* od = std::get_if<world::OdometryReading>(&s[i - 1]);
      before_scan.push_back(od ? std::optional<world::OdometryReading>(*od) : std::nullopt);
    }
  ASSERT_EQ(before_scan.size(), 5u);
  ASSERT_TRUE(before_scan[0] && before_scan[1] && before_scan[2] && before_scan[3]);
  EXPECT_NEAR(before_scan[0]->stamp, 10.025, 1e-9);
  EXPECT_THAT(before_scan[0]->pose, PoseNear(world::Pose2(0.25, -0.125, 2.95), 1e-6));
  EXPECT_NEAR(before_scan[1]->stamp, 10.1, 1e-9);  // the bag's own reading
  EXPECT_THAT(before_scan[1]->pose, PoseNear(world::Pose2(1.0, -0.5, 3.1), 1e-6));
  // 3.1 to 3.3 (read back as 3.3 - 2 pi): +0.16 rad at 80%, not -4.9 rad back through 0.
  EXPECT_NEAR(before_scan[2]->stamp, 10.18, 1e-9);
  EXPECT_THAT(before_scan[2]->pose, PoseNear(world::Pose2(1.8, -0.9, 3.26), 1e-6));
  EXPECT_GE(before_scan[2]->pose.theta, -M_PI);
  EXPECT_LT(before_scan[2]->pose.theta, M_PI);
  EXPECT_NEAR(before_scan[3]->stamp, 10.3, 1e-9);
  EXPECT_FALSE(before_scan[4]);  // 10.4: after the last reading, no extrapolation
}

TEST(RosBagPlayer, InterpolationCanBeTurnedOff) {
  const logs_test::TempDir dir;
  const std::string path = dir.write("ramp.bag", odometry_ramp_bag());
  const sim::RosBagOptions o = sim::load_ros_bag_options(world::YamlNode::load_string("interpolate_odometry: false\n", "bag.yaml"));
  EXPECT_FALSE(o.interpolate_odometry);
  const sim::RosBagPlayer p(path, o);
  EXPECT_EQ(p.stats().odometry_interpolated, 0u);
  EXPECT_EQ(p.measurements().size(), 4u + 5u);
  EXPECT_THROW(sim::load_ros_bag_options(world::YamlNode::load_string("interpolate_odometry: maybe\n", "bag.yaml")),
               world::InputError);
}

TEST(InterpolateOdometry, LinearInXyShorterArcInTheta) {
  const world::OdometryReading a{1.0, world::Pose2(0.0, 0.0, -3.0)}, b{2.0, world::Pose2(2.0, 4.0, 3.0)};
  // -3 to 3 is -0.283 rad the short way (through -pi), not +6 through 0.
  const world::OdometryReading m = sim::interpolate_odometry(a, b, 1.5);
  EXPECT_NEAR(m.stamp, 1.5, 1e-12);
  EXPECT_THAT(m.pose, PoseNear(world::Pose2(1.0, 2.0, -3.0 - 0.5 * (2 * M_PI - 6.0)), 1e-9));
  EXPECT_THAT(sim::interpolate_odometry(a, b, 1.0).pose, PoseNear(a.pose, 1e-12));
}

TEST(RosBagPlayer, OdometryFromANavMsgsOdometryTopic) {
  const logs_test::TempDir dir;
  const std::string path =
      dir.write("o.bag", make_bag(kConnections, {{{2, 1.0, odometry(1.0, 3.0, 4.0, -1.0)},
                                             {1, 1.1, laser_scan(1.05, "laser", {1.0f})}}}));
  const sim::RosBagPlayer p(path);  // auto: /odom has messages
  ASSERT_EQ(p.measurements().size(), 2u);
  EXPECT_THAT(std::get<world::OdometryReading>(p.measurements()[0]).pose, PoseNear(world::Pose2(3, 4, -1), 1e-12));
  EXPECT_FALSE(p.stats().laser_offset_from_tf);
  // Asking for /tf instead finds no odom -> base_link transforms.
  sim::RosBagOptions tf;
  tf.odometry = sim::RosOdometrySource::kTf;
  EXPECT_THROW(sim::RosBagPlayer(path, tf), world::InputError);
}

TEST(RosBagPlayer, WrongOrMissingScanTopicIsAnInputError) {
  const logs_test::TempDir dir;
  const std::string path = dir.write("t.bag", make_bag({kConnections[0], kConnections[1]}, tf_messages()));
  sim::RosBagOptions o;
  o.scan_topic = "/scan";
  EXPECT_THROW(sim::RosBagPlayer(path, o), world::InputError);
  o.scan_topic = "/tf";
  EXPECT_THROW(sim::RosBagPlayer(path, o), world::InputError);
}

// Issue 16: a clock that runs backwards for minutes would interleave two
// stretches of the drive once sorted; it is refused, naming the bag, the
// message and the step. A few seconds back is sorted out.
TEST(RosBagPlayer, AClockThatRunsBackwardsForMinutesIsRefused) {
  const logs_test::TempDir dir;
  std::vector<double> stamps;
  for (int i = 0; i < 3000; ++i) stamps.push_back(1000.0 + 0.1 * i - (i < 1000 ? 0.0 : 300.0));
  const std::string path = dir.write("back.bag", drive_bag(stamps));
  try {
    sim::RosBagPlayer p(path);
    ADD_FAILURE() << "a clock 5 minutes back was accepted";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.file(), path);
    // Message 1001 of each kind goes back 299.9 s; the odometry reading comes first.
    EXPECT_THAT(e.what(), testing::HasSubstr("expected header stamps in time order: odometry reading 1001 (in file "
                                             "order) is stamped 299.9 s before one earlier in the file"));
  }
  stamps.assign({100.0, 100.1, 100.2, 95.0, 100.3});  // 5.2 s back: sorted
  const sim::RosBagPlayer p(dir.write("jitter.bag", drive_bag(stamps)));
  EXPECT_EQ(p.stats().scans, 5u);
  EXPECT_EQ(p.stats().reordered, 2u);  // the 95 s scan and odometry
  EXPECT_NEAR(world::stamp_of(p.measurements().front()), 95.0, 1e-9);
}

// A clock that stops while the robot drives (a paused /clock) is refused
// past 10 scans at one stamp: sorted, the odometry of the whole stall would
// come before its scans. One that leaps ahead plays in file order.
TEST(RosBagPlayer, AClockThatStallsIsRefusedOneThatJumpsAheadPlays) {
  const logs_test::TempDir dir;
  std::vector<double> stamps;
  for (int i = 0; i < 300; ++i) stamps.push_back(i < 100 ? 10.0 + 0.1 * i : 20.0);
  const std::string path = dir.write("stalled.bag", drive_bag(stamps));
  try {
    sim::RosBagPlayer p(path);
    ADD_FAILURE() << "a stalled clock was accepted";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_THAT(e.what(), testing::HasSubstr("expected header stamps that advance: scans 101 to 111 (in file order) "
                                             "are all stamped 20.000 s (at most 10 in a row share a stamp)"));
  }
  stamps.resize(110);  // 10 scans at 20 s: accepted
  EXPECT_EQ(sim::RosBagPlayer(dir.write("short_stall.bag", drive_bag(stamps))).stats().scans, 110u);

  std::vector<double> jump;
  for (int i = 0; i < 300; ++i) jump.push_back(10.0 + 0.1 * i + (i < 100 ? 0.0 : 1e6));
  const sim::RosBagPlayer p(dir.write("jump.bag", drive_bag(jump)));
  EXPECT_EQ(p.stats().scans, 300u);
  EXPECT_EQ(p.stats().reordered, 0u);
  double x = -1.0;
  for (const world::Measurement& m : p.measurements())
    if (const auto* od = std::get_if<world::OdometryReading>(&m)) {
      EXPECT_GT(od->pose.x, x);  // the drive in its order
      x = od->pose.x;
    }
  EXPECT_NEAR(x, 2.0 + 0.01 * 299, 1e-9);
}

TEST(RosBag, Bz2AndLz4ChunksReadLikeUncompressedOnes) {
  const std::string plain = make_bag({kConnections[0], kConnections[1]}, tf_messages());
  const sim::RosBag reference = sim::RosBag::read_bytes(plain, "plain.bag");
  for (const std::string compression : {"bz2", "lz4"}) {
    const std::string bytes = make_bag({kConnections[0], kConnections[1]}, tf_messages(), compression);
    EXPECT_NE(bytes, plain);
    const sim::RosBag b = sim::RosBag::read_bytes(bytes, compression + ".bag");
    ASSERT_EQ(b.messages().size(), reference.messages().size()) << compression;
    for (std::size_t i = 0; i < b.messages().size(); ++i) EXPECT_EQ(b.messages()[i].data, reference.messages()[i].data);
    EXPECT_EQ(compression == "bz2" ? b.chunks().bz2 : b.chunks().lz4, 2u);
  }
}

TEST(ChunkDecompression, RoundTripsAndRejectsDamage) {
  std::string text;
  for (int i = 0; i < 200; ++i) text += "chunk " + std::to_string(i) + ";";
  EXPECT_EQ(sim::decompress_bz2(compress_bz2(text), text.size(), "f", "chunk"), text);
  EXPECT_EQ(sim::decompress_lz4(compress_lz4(text), text.size(), "f", "chunk"), text);
  // The header's size is checked both ways.
  EXPECT_THROW(sim::decompress_bz2(compress_bz2(text), text.size() + 1, "f", "chunk"), world::InputError);
  EXPECT_THROW(sim::decompress_bz2(compress_bz2(text), text.size() - 1, "f", "chunk"), world::InputError);
  EXPECT_THROW(sim::decompress_lz4(compress_lz4(text), text.size() + 1, "f", "chunk"), world::InputError);
  EXPECT_THROW(sim::decompress_lz4(compress_lz4(text), text.size() - 1, "f", "chunk"), world::InputError);
  // Damaged and cut streams.
  std::string bz = compress_bz2(text);
  bz[bz.size() / 2] ^= 0x55;
  EXPECT_THROW(sim::decompress_bz2(bz, text.size(), "f", "chunk"), world::InputError);
  const std::string lz = compress_lz4(text);
  EXPECT_THROW(sim::decompress_lz4(lz.substr(0, lz.size() / 2), text.size(), "f", "chunk"), world::InputError);
  EXPECT_THROW(sim::decompress_lz4("not an lz4 frame", text.size(), "f", "chunk"), world::InputError);
}

// Every cut of a bag either reads (a cut at a record boundary is a shorter
// bag) or throws InputError naming a byte offset; never a crash.
TEST(RosBag, TruncatedBagsAreInputErrors) {
  for (const std::string compression : {"none", "lz4"}) {
    const std::string full = make_bag({kConnections[0], kConnections[1]}, tf_messages(), compression);
    std::size_t errors = 0;
    for (std::size_t cut = 13; cut < full.size(); cut += 7) {
      try {
        const sim::RosBag b = sim::RosBag::read_bytes(full.substr(0, cut), "cut.bag");
        EXPECT_LE(b.messages().size(), 5u);
      } catch (const world::InputError& e) {
        ++errors;
        EXPECT_THAT(e.what(), testing::HasSubstr("cut.bag: 'byte "));
      }
    }
    EXPECT_GT(errors, 100u) << compression;
    // Cut in the middle of the first chunk.
    EXPECT_THROW(sim::RosBag::read_bytes(full.substr(0, 13 + 4200), "cut.bag"), world::InputError);
  }
}

TEST(RosBag, OtherFilesAndVersionsAreInputErrors) {
  EXPECT_THROW(sim::RosBag::read_bytes("#ROSBAG V1.2\nold", "old.bag"), world::InputError);
  EXPECT_THROW(sim::RosBag::read_bytes("CARMEN", "x.bag"), world::InputError);
  EXPECT_THROW(sim::RosBag::read_file("/nonexistent/x.bag"), world::InputError);
  // A record with an unknown op.
  const std::string bad = std::string("#ROSBAG V2.0\n") + record({{"op", op(0x09)}}, "");
  EXPECT_THROW(sim::RosBag::read_bytes(bad, "op.bag"), world::InputError);
}

TEST(RosMessages, LayoutsAreCheckedToTheLastByte) {
  const std::string scan = laser_scan(5.5, "laser", {1.0f, 2.0f});
  const sim::RosLaserScan s = sim::decode_laser_scan(scan, "f", "scan");
  EXPECT_EQ(s.header.frame_id, "laser");
  EXPECT_NEAR(s.header.stamp, 5.5, 1e-9);
  EXPECT_THAT(s.ranges, testing::ElementsAre(1.0f, 2.0f));
  EXPECT_THROW(sim::decode_laser_scan(scan + "x", "f", "scan"), world::InputError);
  EXPECT_THROW(sim::decode_laser_scan(scan.substr(0, scan.size() - 1), "f", "scan"), world::InputError);
  EXPECT_THROW(sim::decode_tf_message(scan, "f", "tf"), world::InputError);
  const auto tf = sim::decode_tf_message(tf_message({{1.0, "/odom", "/base_link", 1, 2, 3.0}}), "f", "tf");
  ASSERT_EQ(tf.size(), 1u);
  EXPECT_EQ(tf[0].child_frame_id, "/base_link");
  EXPECT_NEAR(sim::yaw_of_quaternion(tf[0].rotation), 3.0, 1e-12);
}

TEST(RosBagOptions, LoadsFromStrictYaml) {
  const sim::RosBagOptions o = sim::load_ros_bag_options(
      world::YamlNode::load_string("scan_topic: /scan\nodometry: tf\nbase_frame: base_footprint\n", "bag.yaml"));
  EXPECT_EQ(o.scan_topic, "/scan");
  EXPECT_EQ(o.odometry, sim::RosOdometrySource::kTf);
  EXPECT_EQ(o.base_frame, "base_footprint");
  EXPECT_EQ(o.odom_frame, "odom");
  EXPECT_THROW(sim::load_ros_bag_options(world::YamlNode::load_string("odometry: wheels\n", "bag.yaml")),
               world::InputError);
  EXPECT_THROW(sim::load_ros_bag_options(world::YamlNode::load_string("scan_topik: /scan\n", "bag.yaml")),
               world::InputError);
}

TEST(RosMessages, YawOfQuaternion) {
  EXPECT_NEAR(sim::yaw_of_quaternion({0, 0, 0, 1}), 0.0, 1e-15);
  EXPECT_NEAR(sim::yaw_of_quaternion({0, 0, 1, 0}), M_PI, 1e-15);
  EXPECT_NEAR(sim::yaw_of_quaternion({0, 0, std::sin(-0.25), std::cos(-0.25)}), -0.5, 1e-15);
  EXPECT_EQ(sim::strip_frame_slash("/odom"), "odom");
  EXPECT_EQ(sim::strip_frame_slash("odom"), "odom");
}

}  // namespace
