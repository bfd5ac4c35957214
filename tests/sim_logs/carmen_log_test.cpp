// The CARMEN player on small handmade logs, one record type at a time.

#include "sim/logs/carmen_log.h"
#include "sim/stream_loop.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "log_test_files.h"
#include "matchers.h"
#include "world/input_error.h"

namespace {

using logs_test::TempDir;
using testing_util::PoseNear;

constexpr double kDeg = M_PI / 180.0;

template <typename T>
std::vector<T> all_of(const sim::CarmenLogPlayer& p) {
  std::vector<T> out;
  for (const auto& m : p.measurements())
    if (const T* v = std::get_if<T>(&m)) out.push_back(*v);
  return out;
}

TEST(CarmenBeamAngles, FromMinus90AndCentered) {
  const TempDir dir;
  std::string ranges;
  for (int i = 0; i < 180; ++i) ranges += " 1";
  const std::string log = "FLASER 180" + ranges + " 0 0 0 0 0 0 1.0 host 1.0\n";
  const std::string path = dir.write("a.log", log);

  const sim::CarmenLogPlayer minus90(path);
  const world::LaserScan a = all_of<world::LaserScan>(minus90).at(0);
  EXPECT_NEAR(a.beam_angle(0), -90 * kDeg, 1e-12);
  EXPECT_NEAR(a.beam_angle(90), 0.0, 1e-12);
  EXPECT_NEAR(a.beam_angle(179), 89 * kDeg, 1e-12);

  sim::CarmenLogOptions o;
  o.beam_angles = sim::CarmenBeamAngles::kCentered;
  const world::LaserScan c = all_of<world::LaserScan>(sim::CarmenLogPlayer(path, o)).at(0);
  EXPECT_NEAR(c.beam_angle(0), -89.5 * kDeg, 1e-12);
  EXPECT_NEAR(c.beam_angle(179), 89.5 * kDeg, 1e-12);
}

TEST(CarmenBeamAngles, StepByBeamCount) {
  const TempDir dir;
  std::string ranges;
  for (int i = 0; i < 361; ++i) ranges += " 2";
  const std::string path = dir.write("a.log", "FLASER 361" + ranges + " 0 0 0 0 0 0 1.0 host 1.0\n" +
                                                  "FLASER 3 1 1 1 0 0 0 0 0 0 2.0 host 2.0\n");
  const auto scans = all_of<world::LaserScan>(sim::CarmenLogPlayer(path));
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_NEAR(scans[0].angle_increment, 0.5 * kDeg, 1e-12);
  EXPECT_NEAR(scans[0].beam_angle(360), 90 * kDeg, 1e-12);
  EXPECT_NEAR(scans[1].angle_increment, 90 * kDeg, 1e-12);  // 3 beams: 180° / 2
}

// A raw log: ODOM lines and the scans' odom poses are odometry, TRUEPOS is
// the reference, the front laser sits 0.2 m ahead (PARAM).
TEST(CarmenLogPlayer, RawLayoutStreamsOdometryScanAndTruth) {
  const TempDir dir;
  const std::string path = dir.write("raw.log",
                                     "# CARMEN log\n"
                                     "PARAM robot_frontlaser_offset 0.2 nohost 0\n"
                                     "ODOM 1 2 0.5 0 0 0 10.0 host 10.0\n"
                                     "FLASER 3 1.0 2.0 90 1.1 2.1 0.5 1.0 2.0 0.5 10.5 host 10.5\n"
                                     "TRUEPOS 5 6 0.1 1 2 0.5 10.6 host 10.6\n"
                                     "SYNC tag\n");
  const sim::CarmenLogPlayer p(path);
  EXPECT_FALSE(p.stats().corrected_layout);
  EXPECT_EQ(p.stats().comments, 1u);
  EXPECT_EQ(p.stats().params, 1u);
  EXPECT_EQ(p.stats().other_records, 1u);
  ASSERT_EQ(p.measurements().size(), 4u);
  const auto odo = all_of<world::OdometryReading>(p);
  ASSERT_EQ(odo.size(), 2u);
  EXPECT_EQ(odo[0].stamp, 10.0);
  EXPECT_THAT(odo[1].pose, PoseNear(world::Pose2(1.0, 2.0, 0.5), 1e-12));  // the scan's odom pose
  EXPECT_EQ(odo[1].stamp, 10.5);
  const world::LaserScan scan = std::get<world::LaserScan>(p.measurements()[2]);
  EXPECT_EQ(scan.stamp, 10.5);
  EXPECT_THAT(scan.ranges, testing::ElementsAre(1.0f, 2.0f, 80.0f));  // 90 m: no return, stored as range_max
  EXPECT_EQ(scan.range_max, 80.0);
  EXPECT_THAT(scan.sensor_pose, PoseNear(world::Pose2(0.2, 0.0, 0.0), 1e-12));
  const world::GroundTruth truth = std::get<world::GroundTruth>(p.measurements()[3]);
  EXPECT_EQ(truth.stamp, 10.6);
  EXPECT_THAT(truth.pose, PoseNear(world::Pose2(5, 6, 0.1), 1e-12));
  EXPECT_EQ(p.description(), "carmen: raw.log");

  sim::MeasurementSource& source = const_cast<sim::CarmenLogPlayer&>(p);
  std::size_t n = 0;
  sim::for_each_measurement(source, [&](const world::Measurement&) { ++n; });
  EXPECT_EQ(n, 4u);
}

TEST(CarmenLogPlayer, RearLaserFacesBackwardsAtItsOffset) {
  const TempDir dir;
  const std::string path = dir.write("rear.log",
                                     "PARAM robot_rearlaser_offset -0.1 nohost 0\n"
                                     "PARAM robot_rearlaser_side_offset 0.05 nohost 0\n"
                                     "RLASER 2 1 1 0 0 0 0 0 0 3.0 host 3.0\n");
  const sim::CarmenLogPlayer p(path);
  EXPECT_EQ(p.stats().rear_scans, 1u);
  const auto scans = all_of<world::LaserScan>(p);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_THAT(scans[0].sensor_pose, PoseNear(world::Pose2(-0.1, 0.05, M_PI), 1e-12));
}

// ROBOTLASER1 carries its own angles, maximum range and both poses.
TEST(CarmenLogPlayer, RobotLaser1) {
  const TempDir dir;
  const std::string path = dir.write(
      "rl.log",
      "ROBOTLASER1 0 -1.5 3.0 0.75 10.0 0.01 0 5 1 2 3 4 11 2 0.5 0.6 2.0 1.0 0 1.5 1.0 0 0 0 0 0 0 20.0 h 20.0\n");
  const sim::CarmenLogPlayer p(path);
  EXPECT_EQ(p.stats().robot_laser_scans, 1u);
  const auto scans = all_of<world::LaserScan>(p);
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].angle_min, -1.5);
  EXPECT_EQ(scans[0].angle_increment, 0.75);
  EXPECT_EQ(scans[0].range_max, 10.0);
  EXPECT_THAT(scans[0].ranges, testing::ElementsAre(1.0f, 2.0f, 3.0f, 4.0f, 10.0f));
  // laser (2, 1, 0) seen from the robot (1.5, 1, 0): 0.5 m straight ahead.
  EXPECT_THAT(scans[0].sensor_pose, PoseNear(world::Pose2(0.5, 0.0, 0.0), 1e-12));
  const auto odo = all_of<world::OdometryReading>(p);
  ASSERT_EQ(odo.size(), 1u);
  EXPECT_THAT(odo[0].pose, PoseNear(world::Pose2(1.5, 1.0, 0.0), 1e-12));
}

// The GMapping corrected layout: raw odometry rebuilt from the ODOM lines,
// resets dropped, FLASER poses as ground truth.
const char* kCorrectedLog =
    "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
    "ODOM 1 0 0 0 0 0 2.0 h 2.0\n"
    "FLASER 2 1 1 1.1 0.1 0 1.1 0.1 0 2.0 h 2.0\n"
    "ODOM 1.1 0.1 0 0 0 0 0 h 0\n"
    "NEFF 10\n"
    "ODOM 1.1 0.1 1.5707963267948966 0 0 0 3.0 h 3.0\n"
    "ODOM 1.1 1.1 1.5707963267948966 0 0 0 4.0 h 4.0\n"
    "FLASER 2 1 1 1.2 1.0 1.5 1.2 1.0 1.5 4.0 h 4.0\n"
    "ODOM 1.2 1.0 1.5 0 0 0 8.6e-67 h 8.6e-67\n";

TEST(CarmenLogPlayer, CorrectedLayoutRebuildsRawOdometry) {
  const TempDir dir;
  const sim::CarmenLogPlayer p(dir.write("c.log", kCorrectedLog));
  EXPECT_TRUE(p.stats().corrected_layout);
  EXPECT_EQ(p.stats().odometry_resets, 2u);
  EXPECT_EQ(p.stats().other_records, 1u);
  const auto odo = all_of<world::OdometryReading>(p);
  ASSERT_EQ(odo.size(), 4u);
  EXPECT_THAT(odo[0].pose, PoseNear(world::Pose2(0, 0, 0), 1e-12));
  EXPECT_THAT(odo[1].pose, PoseNear(world::Pose2(1, 0, 0), 1e-12));
  // After the reset at (1.1, 0.1, 0): a quarter turn, then 1 m ahead.
  EXPECT_THAT(odo[2].pose, PoseNear(world::Pose2(1, 0, M_PI / 2), 1e-12));
  EXPECT_THAT(odo[3].pose, PoseNear(world::Pose2(1, 1, M_PI / 2), 1e-12));
  EXPECT_EQ(odo[3].stamp, 4.0);
  const auto truth = all_of<world::GroundTruth>(p);
  ASSERT_EQ(truth.size(), 2u);
  EXPECT_THAT(truth[0].pose, PoseNear(world::Pose2(1.1, 0.1, 0), 1e-12));
  EXPECT_EQ(truth[1].stamp, 4.0);
  EXPECT_EQ(p.stats().stamps_adjusted, 0u);  // the resets' stamps (0, 8.6e-67) are never used
  // Order at a scan: odometry, truth, scan.
  EXPECT_TRUE(std::holds_alternative<world::OdometryReading>(p.measurements()[1]));
  EXPECT_TRUE(std::holds_alternative<world::GroundTruth>(p.measurements()[2]));
  EXPECT_TRUE(std::holds_alternative<world::LaserScan>(p.measurements()[3]));
}

TEST(CarmenLogPlayer, CorrectedLayoutCanBeSwitchedOff) {
  const TempDir dir;
  sim::CarmenLogOptions o;
  o.corrected_log = sim::CorrectedLogLayout::kNo;
  const sim::CarmenLogPlayer p(dir.write("c.log", kCorrectedLog), o);
  EXPECT_FALSE(p.stats().corrected_layout);
  EXPECT_EQ(all_of<world::OdometryReading>(p).size(), 8u);  // 6 ODOM + 2 scan odom poses
  EXPECT_TRUE(all_of<world::GroundTruth>(p).empty());
  // The resets' stamps 0 and 8.6e-67 go back: raised to the stamp before them.
  EXPECT_EQ(p.stats().stamps_adjusted, 2u);
}

TEST(CarmenLogPlayer, AutoDetectionKeepsRawLogsRaw) {
  const TempDir dir;
  // The scan's pose equals its odom pose, but the next ODOM is no reset.
  const sim::CarmenLogPlayer p(dir.write("r.log",
                                         "FLASER 2 1 1 1 0 0 1 0 0 2.0 h 2.0\n"
                                         "ODOM 1.5 0 0 0 0 0 2.1 h 2.1\n"));
  EXPECT_FALSE(p.stats().corrected_layout);
}

TEST(StampRule, ScansKeepTheirStampsOthersAreClampedBetween) {
  std::vector<double> stamps{1, 3, 2, 2.5, 2.4, 5, 4};
  const std::vector<bool> is_scan{false, false, false, true, true, false, false};
  std::size_t scans_changed = 99;
  EXPECT_EQ(sim::make_stamps_non_decreasing(stamps, is_scan, &scans_changed), 4u);
  EXPECT_EQ(scans_changed, 1u);
  EXPECT_THAT(stamps, testing::ElementsAre(1, 2.5, 2.5, 2.5, 2.5, 5, 5));
}

TEST(CarmenLogPlayer, CountsBackwardStamps) {
  const TempDir dir;
  const sim::CarmenLogPlayer p(dir.write("t.log",
                                         "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                                         "FLASER 1 1 0 0 0 0 0 0 3.0 h 3.0\n"
                                         "FLASER 1 1 0 0 0 0 0 0 2.0 h 2.0\n"));
  EXPECT_EQ(p.stats().scan_stamps_adjusted, 1u);
  EXPECT_EQ(p.stats().stamps_adjusted, 1u);  // one stamp per record: the scan's odom reading shares it
  double last = -1;
  for (const auto& m : p.measurements()) {
    EXPECT_GE(world::stamp_of(m), last);
    last = world::stamp_of(m);
  }
}

// Issue 16: a clock that stops while the robot drives freezes the stream at
// one stamp, as one that runs backwards would: past 10 scans at one stamp it
// is refused at the line of the 11th.
TEST(CarmenLogPlayer, AClockThatStallsIsRefused) {
  const TempDir dir;
  auto log = [](int scans_at_five) {
    std::string text;
    for (int i = 0; i < 5 + scans_at_five; ++i) {
      const std::string t = i < 5 ? std::to_string(1 + i) : "5";
      text += "ODOM " + std::to_string(0.1 * i) + " 0 0 0 0 0 " + t + " h " + t + "\n";
      text += "FLASER 1 1 0 0 0 0 0 0 " + t + " h " + t + "\n";
    }
    return text;
  };
  EXPECT_EQ(sim::CarmenLogPlayer(dir.write("ten.log", log(9))).stats().front_scans, 14u);  // 10 scans at 5 s
  const std::string path = dir.write("stalled.log", log(10));
  try {
    sim::CarmenLogPlayer p(path);
    ADD_FAILURE() << "a stalled clock was accepted";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.line(), 30);
    EXPECT_THAT(e.what(), testing::HasSubstr(path + ":30: expected scan stamps that advance, the clock stops at 5.000 s "
                                                    "from line 10 (at most 10 scans in a row share a stamp)"));
  }
}

const char* kCorruptLog =
    "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
    "ODOM 1 x 0 0 0 0 2.0 h 2.0\n"
    "FLASER 180 1 2 3\n"
    "\x01\x02garbage\x7f\n"
    "ODOM 2 0 0 0 0 0 3.0 h 3.0\n"
    "FLASER 2 1 1 1 0 0 1 0";  // truncated last line, no newline

TEST(CarmenLogPlayer, SkipsCorruptLinesAndSaysWhere) {
  const TempDir dir;
  const std::string path = dir.write("bad.log", kCorruptLog);
  const sim::CarmenLogPlayer p(path);
  EXPECT_EQ(p.stats().corrupt_lines, 4u);
  EXPECT_EQ(p.stats().lines, 6u);
  ASSERT_EQ(p.problems().size(), 4u);
  EXPECT_THAT(p.problems()[0], testing::HasSubstr(path + ":2: 'ODOM': field 3"));
  EXPECT_THAT(p.problems()[1], testing::HasSubstr(path + ":3: 'FLASER'"));
  EXPECT_THAT(p.problems()[2], testing::HasSubstr(path + ":4:"));
  EXPECT_THAT(p.problems()[3], testing::HasSubstr(path + ":6:"));
  EXPECT_EQ(all_of<world::OdometryReading>(p).size(), 2u);
}

TEST(CarmenLogPlayer, CorruptLineCanBeFatal) {
  const TempDir dir;
  const std::string path = dir.write("bad.log", kCorruptLog);
  sim::CarmenLogOptions o;
  o.corrupt_lines = sim::CorruptLinePolicy::kFatal;
  try {
    sim::CarmenLogPlayer p(path, o);
    FAIL() << "expected an InputError";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "ODOM");
  }
}

TEST(CarmenLogPlayer, MissingOrEmptyLogIsAnInputError) {
  const TempDir dir;
  EXPECT_THROW(sim::CarmenLogPlayer(dir.file("none.log")), world::InputError);
  EXPECT_THROW(sim::CarmenLogPlayer(dir.write("empty.log", "# nothing\n")), world::InputError);
}

TEST(CarmenLogPlayer, CameraLinesJoinTheStreamAfterTheirStamp) {
  const TempDir dir;
  const sim::CarmenLogPlayer p(dir.write("cam.log",
                                         "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                                         "CAMDET cam_a 320.5 240.25 18 0.9 1.5 h 1.5\n"
                                         "CAMNODET cam_b 1.6\n"
                                         "ODOM 0.1 0 0 0 0 0 1.6 h 1.6\n"
                                         "ODOM 0.2 0 0 0 0 0 1.7 h 1.7\n"));
  EXPECT_EQ(p.stats().camera_lines, 2u);
  // Each line after every other measurement of its stamp: CAMNODET at 1.6
  // after the ODOM stamped 1.6 that follows it in the file.
  const auto& m = p.measurements();
  ASSERT_EQ(m.size(), 5u);
  EXPECT_TRUE(std::holds_alternative<world::OdometryReading>(m[0]));
  const auto* seen = std::get_if<world::MarkerObservation>(&m[1]);
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(seen->camera_id, "cam_a");
  EXPECT_EQ(seen->stamp, 1.5);
  ASSERT_TRUE(seen->marker.has_value());
  EXPECT_EQ(seen->marker->centre, Eigen::Vector2d(320.5, 240.25));
  EXPECT_EQ(seen->marker->size_px, 18.0);
  EXPECT_EQ(seen->marker->confidence, 0.9);
  EXPECT_TRUE(std::holds_alternative<world::OdometryReading>(m[2]));
  const auto* empty = std::get_if<world::MarkerObservation>(&m[3]);
  ASSERT_NE(empty, nullptr);
  EXPECT_EQ(empty->camera_id, "cam_b");
  EXPECT_FALSE(empty->marker.has_value());
  EXPECT_TRUE(std::holds_alternative<world::OdometryReading>(m[4]));
}

TEST(CarmenLogOptions, LoadsFromStrictYaml) {
  const auto o = sim::load_carmen_log_options(
      world::YamlNode::load_string("beam_angles: centered\nrange_max: 50\ncorrected_log: no\n", "opts.yaml"));
  EXPECT_EQ(o.beam_angles, sim::CarmenBeamAngles::kCentered);
  EXPECT_EQ(o.range_max, 50.0);
  EXPECT_EQ(o.corrected_log, sim::CorrectedLogLayout::kNo);
  EXPECT_THROW(sim::load_carmen_log_options(world::YamlNode::load_string("range_mx: 50\n", "opts.yaml")),
               world::InputError);
  EXPECT_THROW(sim::load_carmen_log_options(world::YamlNode::load_string("corrected_log: maybe\n", "opts.yaml")),
               world::InputError);
}

}  // namespace
