// Odometry faults (sim/odometry_faults.h): the strict loader, the schedule,
// and each fault on hand-checkable increments; then through the CARMEN
// player as `--log-option odometry_faults=...` gives them.

#include "sim/odometry_faults.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "log_test_files.h"
#include "matchers.h"
#include "sim/logs/carmen_log.h"
#include "world/input_error.h"

namespace {

using testing_util::PoseNear;
using Kind = sim::OdometryFault::Kind;

sim::OdometryFaultsConfig parse(const std::string& text) {
  return sim::parse_odometry_faults(world::YamlNode::load_string(text, "faults.yaml"));
}

// The message of the InputError `text` raises (empty: none).
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const world::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OdometryFaultsConfig, ReadsEveryKind) {
  const auto c = parse(
      "sign_flips: {count: 20, duration: [1, 7]}\n"
      "stalls: {rate_per_minute: 0.5, duration: [2, 3]}\n"
      "gaps: {count: 1, duration: [10, 10]}\n"
      "jumps: {rate_per_minute: 2, translation: [0.2, 0.5], rotation: [0, 0.4]}\n");
  EXPECT_EQ(c.sign_flips.timing.count, 20);
  EXPECT_EQ(c.sign_flips.min_duration, 1.0);
  EXPECT_EQ(c.sign_flips.max_duration, 7.0);
  EXPECT_EQ(c.stalls.timing.rate_per_minute, 0.5);
  EXPECT_EQ(c.gaps.min_duration, 10.0);
  EXPECT_EQ(c.jumps.timing.rate_per_minute, 2.0);
  EXPECT_EQ(c.jumps.max_translation, 0.5);
  EXPECT_EQ(c.jumps.max_rotation, 0.4);
  EXPECT_TRUE(c.any());
  EXPECT_FALSE(parse("{}").any());
}

TEST(OdometryFaultsConfig, RefusesBadInputNamingTheKey) {
  EXPECT_THAT(error_of("sign_flip: {count: 2}\n"), testing::HasSubstr("sign_flip"));
  EXPECT_THAT(error_of("stalls: {count: 2, length: [1, 2]}\n"), testing::HasSubstr("stalls.length"));
  EXPECT_THAT(error_of("sign_flips: {count: 2, duration: [7, 1]}\n"), testing::HasSubstr("sign_flips.duration"));
  EXPECT_THAT(error_of("sign_flips: {count: 2, duration: [0, 1]}\n"), testing::HasSubstr("0 < min"));
  EXPECT_THAT(error_of("gaps: {count: 2, duration: [1]}\n"), testing::HasSubstr("gaps.duration"));
  EXPECT_THAT(error_of("stalls: {count: -1}\n"), testing::HasSubstr("stalls.count"));
  EXPECT_THAT(error_of("stalls: {rate_per_minute: -1}\n"), testing::HasSubstr("stalls.rate_per_minute"));
  EXPECT_THAT(error_of("stalls: {count: 1, rate_per_minute: 1}\n"), testing::HasSubstr("not both"));
  EXPECT_THAT(error_of("jumps: {count: 1, rotation: [0, 4]}\n"), testing::HasSubstr("jumps.rotation"));
  EXPECT_THAT(error_of("jumps: {count: 1, duration: [1, 2]}\n"), testing::HasSubstr("jumps.duration"));
  EXPECT_THAT(error_of("jumps: {count: 1, translation: [-1, 2]}\n"), testing::HasSubstr("jumps.translation"));
}

TEST(OdometryFaultSchedule, CountPlacesOnePerSlotWithDurationsInRange) {
  const auto c = parse("sign_flips: {count: 20, duration: [1, 7]}\n");
  const auto s = sim::schedule_odometry_faults(c, 100.0, 2100.0, 3);
  ASSERT_EQ(s.size(), 20u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].kind, Kind::kSignFlip);
    EXPECT_GE(s[i].end - s[i].start, 1.0);
    EXPECT_LE(s[i].end - s[i].start, 7.0);
    // Slot i is [100 + 100 i, 200 + 100 i).
    EXPECT_GE(s[i].start, 100.0 + 100.0 * i);
    EXPECT_LE(s[i].end, 200.0 + 100.0 * i);
  }
  // Deterministic from the seed; another seed, another schedule.
  const auto again = sim::schedule_odometry_faults(c, 100.0, 2100.0, 3);
  const auto other = sim::schedule_odometry_faults(c, 100.0, 2100.0, 4);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].start, again[i].start);
    EXPECT_EQ(s[i].end, again[i].end);
  }
  EXPECT_NE(s[0].start, other[0].start);
}

TEST(OdometryFaultSchedule, RateGivesAPoissonCountAndKindsDrawIndependently) {
  // 3 per minute over 200 minutes: 600 expected, sd 24.5.
  const auto c = parse("stalls: {rate_per_minute: 3, duration: [0.5, 0.5]}\n");
  const auto s = sim::schedule_odometry_faults(c, 0.0, 12000.0, 1);
  EXPECT_NEAR(static_cast<double>(s.size()), 600.0, 4 * 24.5);
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_GE(s[i].start, s[i - 1].end) << "stretches never overlap";
  // Adding jumps leaves the stalls where they were.
  const auto with_jumps = sim::schedule_odometry_faults(
      parse("stalls: {rate_per_minute: 3, duration: [0.5, 0.5]}\njumps: {count: 5}\n"), 0.0, 12000.0, 1);
  std::vector<double> stall_starts;
  for (const auto& f : with_jumps)
    if (f.kind == Kind::kStall) stall_starts.push_back(f.start);
  ASSERT_EQ(stall_starts.size(), s.size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(stall_starts[i], s[i].start);
}

// A robot driving straight along x at 1 m/s, read at 1 Hz, through one fault.
std::vector<std::optional<world::OdometryReading>> drive_through(const sim::OdometryFault& fault) {
  sim::OdometryFaultInjector injector({fault});
  std::vector<std::optional<world::OdometryReading>> out;
  for (int t = 0; t <= 6; ++t) out.push_back(injector.apply({static_cast<double>(t), world::Pose2(t, 0.0, 0.1 * t)}));
  return out;
}

TEST(OdometryFaultInjector, SignFlipReportsTheOppositeIncrements) {
  // Readings at 2 and 3 s are in [1.5, 3.5): their increments are reversed.
  const auto r = drive_through({Kind::kSignFlip, 1.5, 3.5, {}});
  EXPECT_THAT(r[1]->pose, PoseNear(world::Pose2(1.0, 0.0, 0.1), 1e-12));
  // The increment from (1, 0, 0.1) to (2, 0, 0.2), reversed.
  const world::Pose2 d = world::Pose2(1.0, 0.0, 0.1).between(world::Pose2(2.0, 0.0, 0.2));
  EXPECT_THAT(r[2]->pose, PoseNear(world::Pose2(1.0, 0.0, 0.1).compose(world::Pose2(-d.x, -d.y, -d.theta)), 1e-12));
  // After the stretch the increments are true again, from where the faulty pose is.
  const world::Pose2 d45 = world::Pose2(4.0, 0.0, 0.4).between(world::Pose2(5.0, 0.0, 0.5));
  EXPECT_THAT(r[4]->pose.between(r[5]->pose), PoseNear(d45, 1e-12));
  // Two steps back from (1, 0): the reading at 3 s is behind where it started.
  EXPECT_LT(r[3]->pose.x, 0.0);
}

TEST(OdometryFaultInjector, StallReportsNoMotionAndGapReportsNothing) {
  const auto stall = drive_through({Kind::kStall, 1.5, 3.5, {}});
  EXPECT_THAT(stall[3]->pose, PoseNear(world::Pose2(1.0, 0.0, 0.1), 1e-12));
  EXPECT_THAT(stall[4]->pose, PoseNear(world::Pose2(1.0, 0.0, 0.1).compose(world::Pose2(3.0, 0.0, 0.3).between(world::Pose2(4.0, 0.0, 0.4))), 1e-12));
  const auto gap = drive_through({Kind::kGap, 1.5, 3.5, {}});
  EXPECT_FALSE(gap[2].has_value());
  EXPECT_FALSE(gap[3].has_value());
  // The first reading after the gap carries the whole motion: here the truth.
  EXPECT_THAT(gap[4]->pose, PoseNear(world::Pose2(4.0, 0.0, 0.4), 1e-12));
}

TEST(OdometryFaultInjector, JumpAddsItsOffsetOnce) {
  const world::Pose2 offset(0.3, -0.4, 0.2);
  const auto r = drive_through({Kind::kJump, 2.5, 2.5, offset});
  const world::Pose2 d = world::Pose2(2.0, 0.0, 0.2).between(world::Pose2(3.0, 0.0, 0.3));
  EXPECT_THAT(r[3]->pose, PoseNear(world::Pose2(2.0, 0.0, 0.2).compose(d).compose(offset), 1e-12));
  EXPECT_THAT(r[3]->pose.between(r[4]->pose), PoseNear(world::Pose2(3.0, 0.0, 0.3).between(world::Pose2(4.0, 0.0, 0.4)), 1e-12));
}

TEST(OdometryFaultsInALog, CarmenPlayerAppliesThemFromItsOptions) {
  const logs_test::TempDir dir;
  std::string log;
  for (int t = 0; t <= 100; ++t)
    log += "ODOM " + std::to_string(0.1 * t) + " 0 0 0.1 0 0 " + std::to_string(t) + " host " + std::to_string(t) + "\n";
  const std::string path = dir.write("a.log", log);
  const auto options = sim::load_carmen_log_options(
      world::YamlNode::load_string("odometry_faults: {gaps: {count: 2, duration: [5, 5]}}\n", "--log-option"));
  const sim::CarmenLogPlayer faulty(path, options);
  const sim::CarmenLogPlayer clean(path);
  EXPECT_EQ(clean.measurements().size(), 101u);
  // Two gaps of 5 s at 1 Hz: 10 readings (5 each; a slot of 50 s holds one).
  EXPECT_EQ(faulty.stats().odometry_dropped, 10u);
  EXPECT_EQ(faulty.measurements().size(), 91u);
  EXPECT_THROW(sim::load_carmen_log_options(
                   world::YamlNode::load_string("odometry_faults: {flips: {count: 2}}\n", "--log-option")),
               world::InputError);
}

}  // namespace
