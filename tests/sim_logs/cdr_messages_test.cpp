// The CDR (XCDR1) decoders on handmade messages (cdr_writer.h): both
// endians give the same values, alignment after strings, the NUL, padding,
// and damage refused with the message named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cdr_writer.h"
#include "input_error_of.h"
#include "sim/logs/ros_messages.h"

namespace {

using sim::MessageEncoding;
using testing::HasSubstr;
using testing_util::input_error_of;

TEST(CdrMessages, LaserScanInBothEndians) {
  for (bool be : {false, true}) {
    SCOPED_TRACE(be);
    const sim::RosLaserScan s =
        sim::decode_laser_scan(cdr_test::laser_scan(100.25, "laser", {1.0f, 2.5f, 3.0f}, be), "f", "m", MessageEncoding::kCdr);
    EXPECT_DOUBLE_EQ(s.header.stamp, 100 + 1e-9 * 250000000);
    EXPECT_EQ(s.header.frame_id, "laser");
    EXPECT_FLOAT_EQ(s.angle_min, -1.0f);
    EXPECT_FLOAT_EQ(s.angle_increment, 0.5f);
    EXPECT_FLOAT_EQ(s.range_max, 5.0f);
    EXPECT_THAT(s.ranges, testing::ElementsAre(1.0f, 2.5f, 3.0f));
    EXPECT_TRUE(s.intensities.empty());
  }
}

TEST(CdrMessages, DoublesAlignToEightAfterStrings) {
  // After the header's "odom" and NUL (body bytes 12-16) the child name's
  // length aligns to 20, its text ends at 34, the position's doubles start at 40.
  for (bool be : {false, true}) {
    const std::string m = cdr_test::odometry(7.5, 1.25, -2.0, 0.5, be);
    const sim::RosOdometry o = sim::decode_odometry(m, "f", "m", MessageEncoding::kCdr);
    EXPECT_EQ(o.child_frame_id, "base_link");
    EXPECT_DOUBLE_EQ(o.position.x(), 1.25);
    EXPECT_DOUBLE_EQ(o.position.y(), -2.0);
    EXPECT_NEAR(sim::yaw_of_quaternion(o.orientation), 0.5, 1e-12);
  }
}

TEST(CdrMessages, TransformsAndPoses) {
  const auto tf = sim::decode_tf_message(
      cdr_test::tf_message({{5.0, "odom", "base_link", 1, 2, 0.3}, {5.0, "base_link", "laser", 0.135, 0, 0}}, true),
      "f", "m", MessageEncoding::kCdr);
  ASSERT_EQ(tf.size(), 2u);
  EXPECT_EQ(tf[1].child_frame_id, "laser");
  EXPECT_DOUBLE_EQ(tf[1].translation.x(), 0.135);
  EXPECT_NEAR(sim::yaw_of_quaternion(tf[0].rotation), 0.3, 1e-12);
  for (bool covariance : {false, true}) {
    const sim::RosPoseStamped p = sim::decode_pose_stamped(cdr_test::pose_stamped(3.0, 4, 5, -1, covariance), "f", "m",
                                                           covariance, MessageEncoding::kCdr);
    EXPECT_DOUBLE_EQ(p.position.y(), 5.0);
    EXPECT_NEAR(sim::yaw_of_quaternion(p.orientation), -1.0, 1e-12);
  }
}

TEST(CdrMessages, PaddingUpToThreeBytesAtTheEnd) {
  const std::string m = cdr_test::laser_scan(1.0, "laser", {1.0f});
  EXPECT_NO_THROW(sim::decode_laser_scan(m + std::string(3, '\0'), "f", "m", MessageEncoding::kCdr));
  EXPECT_THAT(input_error_of([&] { sim::decode_laser_scan(m + std::string(4, '\0'), "f", "m", MessageEncoding::kCdr); }),
              HasSubstr("the message to end after"));
}

TEST(CdrMessages, AStringLongerThanItsMessage) {
  std::string m = cdr_test::laser_scan(1.0, "laser", {1.0f});
  m[4 + 8] = '\x7f';  // the frame name's length, little-endian: 127 bytes
  const std::string e = input_error_of([&] { sim::decode_laser_scan(m, "run.mcap", "message 3 on /scan", MessageEncoding::kCdr); });
  EXPECT_THAT(e, HasSubstr("run.mcap: 'message 3 on /scan': expected an array or string length within the message, got 127"));
}

TEST(CdrMessages, AStringWithoutItsNul) {
  std::string m = cdr_test::laser_scan(1.0, "laser", {1.0f});
  m[4 + 12 + 5] = 'x';  // the NUL after "laser"
  EXPECT_THAT(input_error_of([&] { sim::decode_laser_scan(m, "f", "m", MessageEncoding::kCdr); }), HasSubstr("NUL"));
}

TEST(CdrMessages, OtherEncapsulationsRefused) {
  std::string m = cdr_test::laser_scan(1.0, "laser", {1.0f});
  m[1] = '\x03';
  EXPECT_THAT(input_error_of([&] { sim::decode_laser_scan(m, "f", "m", MessageEncoding::kCdr); }),
              HasSubstr("got 00 03 (parameter-list CDR)"));
  EXPECT_THAT(input_error_of([&] { sim::decode_laser_scan("\0\1", "f", "m", MessageEncoding::kCdr); }),
              HasSubstr("4-byte CDR encapsulation header"));
}

TEST(CdrMessages, ACorruptTransformCountAllocatesNothing) {
  std::string m = cdr_test::tf_message({{5.0, "odom", "base_link", 1, 2, 0.3}});
  m.replace(4, 4, std::string("\xff\xff\xff\x0f", 4));
  EXPECT_THAT(input_error_of([&] { sim::decode_tf_message(m, "f", "m", MessageEncoding::kCdr); }),
              HasSubstr("transforms, got 268435455"));
}

}  // namespace
