// The measurement stream: order, rates, frame sensors and camera events.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim/example_scenes.h"
#include "sim/stream_loop.h"
#include "sim/seeding.h"
#include "sim_test_util.h"

using sim_test::FakeCamera;
using sim_test::run;

namespace {

int rank(const world::Measurement& m) {
  // The documented order within one stamp.
  if (std::holds_alternative<world::Event>(m)) return 0;
  if (std::holds_alternative<world::OdometryReading>(m)) return 1;
  if (std::holds_alternative<world::GroundTruth>(m)) return 2;
  if (std::holds_alternative<world::LaserScan>(m)) return 3;
  return 4;
}

}  // namespace

TEST(SimulatorStream, TimeOrderedWithTheConfiguredRates) {
  sim::SimulatorConfig c = sim::office_patrol_config(7, 10.0);
  c.events.push_back({3.0, sim::EventConfig::Kind::kCameraOff, {}, "east"});
  c.events.push_back({5.0, sim::EventConfig::Kind::kCameraOn, {}, "east"});
  sim::Simulator s(c);
  int east_captures = 0, west_captures = 0;
  s.add_frame_sensor(std::make_unique<FakeCamera>("east", 0.1, &east_captures));
  s.add_frame_sensor(std::make_unique<FakeCamera>("west", 0.25, &west_captures));
  std::map<std::string, int> counts;
  double last_stamp = -1.0;
  int last_rank = -1;
  double last_truth_stamp = -1.0, last_truth_x = 0.0;
  int wrong_frames = 0;
  int out_of_order = 0, duplicate_truths = 0, frames_while_off = 0;
  run(s, [&](const world::Measurement& m) {
    const double t = world::stamp_of(m);
    if (t < last_stamp || (t == last_stamp && rank(m) < last_rank)) ++out_of_order;
    last_stamp = t, last_rank = rank(m);
    if (auto g = std::get_if<world::GroundTruth>(&m)) {
      if (g->stamp == last_truth_stamp) ++duplicate_truths;
      last_truth_stamp = g->stamp;
      last_truth_x = g->pose.x;
      ++counts["truth"];
    }
    if (std::holds_alternative<world::OdometryReading>(m)) ++counts["odometry"];
    if (std::holds_alternative<world::LaserScan>(m)) ++counts["laser"];
    if (std::holds_alternative<world::Event>(m)) ++counts["event"];
    if (auto f = std::get_if<world::CameraFrame>(&m)) {
      ++counts[f->camera_id];
      // Stamped by the simulator, rendered from the scene at that stamp.
      if (f->stamp != last_truth_stamp || f->image.at<cv::Vec3b>(0, 0)[0] != std::lround(last_truth_x * 10.0) % 256)
        ++wrong_frames;
      if (f->camera_id == "east" && f->stamp >= 3.0 - 1e-9 && f->stamp < 5.0 - 1e-9) ++frames_while_off;
    }
  });
  EXPECT_EQ(out_of_order, 0);
  EXPECT_EQ(duplicate_truths, 0);
  EXPECT_EQ(counts["odometry"], 201);  // 20 Hz over [0, 10] s, both ends included
  EXPECT_EQ(counts["laser"], 101);
  EXPECT_EQ(counts["truth"], 201);     // laser and 0.25 s frame stamps are odometry stamps too
  EXPECT_EQ(counts["event"], 2);
  EXPECT_EQ(counts["west"], 41);
  EXPECT_EQ(counts["east"], 101 - 20);  // off for 20 frames in [3, 5)
  EXPECT_EQ(east_captures, 81);         // not even asked while off
  EXPECT_EQ(frames_while_off, 0);
  EXPECT_EQ(wrong_frames, 0);
  EXPECT_EQ(s.description(), "simulator: office");
}

TEST(SimulatorStream, StateQueriesDescribeTheLatestStamp) {
  sim::Simulator s(sim::office_patrol_config(3, 2.0));
  int checked = 0, mismatched = 0;
  sim::for_each_measurement(s, [&](const world::Measurement& m) {
    if (auto g = std::get_if<world::GroundTruth>(&m)) {
      ++checked;
      if (s.time() != g->stamp || s.true_pose().x != g->pose.x || s.scene().robots.front().theta != g->pose.theta) ++mismatched;
    }
  });
  EXPECT_EQ(checked, 41);
  EXPECT_EQ(mismatched, 0);
}

TEST(SimulatorStream, EndsAtTheDurationAndStaysEnded) {
  sim::SimulatorConfig c = sim_test::exact_config(sim_test::empty_room(), {0, 0, 0}, 0.5);
  sim::Simulator s(c);
  double last = 0.0;
  run(s, [&](const world::Measurement& m) { last = world::stamp_of(m); });
  EXPECT_DOUBLE_EQ(last, 0.5);
  EXPECT_FALSE(s.next().has_value());
}

TEST(SimulatorStream, LateCameraFramesArriveLaterWithTheirCaptureStamps) {
  // 0.3 s latency at 10 Hz: the frame captured at t arrives after the
  // odometry of t + 0.3, drawn from the scene at t.
  sim::SimulatorConfig c = sim::office_patrol_config(7, 3.0);
  sim::Simulator s(c);
  int captures = 0;
  s.add_frame_sensor(std::make_unique<FakeCamera>("late", 0.1, &captures, 0.3));
  std::map<double, double> truth_x;  // stamp -> true x
  double latest_odometry = -1.0;
  int frames = 0, wrong_lag = 0, wrong_scene = 0;
  run(s, [&](const world::Measurement& m) {
    if (auto g = std::get_if<world::GroundTruth>(&m)) truth_x[g->stamp] = g->pose.x;
    if (auto o = std::get_if<world::OdometryReading>(&m)) latest_odometry = o->stamp;
    if (auto f = std::get_if<world::CameraFrame>(&m)) {
      ++frames;
      if (std::abs(latest_odometry - f->stamp - 0.3) > 1e-9) ++wrong_lag;
      if (f->image.at<cv::Vec3b>(0, 0)[0] != std::lround(truth_x.at(f->stamp) * 10.0) % 256) ++wrong_scene;
    }
  });
  EXPECT_EQ(captures, 31);  // [0, 3] s at 10 Hz
  EXPECT_EQ(frames, 28);    // those captured after 2.7 s would arrive after the end
  EXPECT_EQ(wrong_lag, 0);
  EXPECT_EQ(wrong_scene, 0);
}

// odometry.faults: the same run with one sign-flip stretch reports, inside
// it, the opposite of each increment the fault-free run reports, and the
// same increments everywhere else (the faults draw from their own engine).
TEST(SimulatorStream, OdometrySignFlipReversesTheIncrementsOnlyInsideItsStretch) {
  sim::SimulatorConfig c = sim::office_patrol_config(7, 10.0);
  c.robots[0].odometry.model = sim::OdometryNoiseConfig::Model::kThrun;  // noisy: a shifted stream would show
  auto odometry_of = [](const sim::SimulatorConfig& config) {
    sim::Simulator s(config);
    std::vector<world::OdometryReading> out;
    sim_test::run(s, [&](const world::Measurement& m) {
      if (auto* o = std::get_if<world::OdometryReading>(&m)) out.push_back(*o);
    });
    return out;
  };
  const auto clean = odometry_of(c);
  c.robots[0].odometry.faults.sign_flips.timing.count = 1;
  c.robots[0].odometry.faults.sign_flips.min_duration = c.robots[0].odometry.faults.sign_flips.max_duration = 3.0;
  const auto faulty = odometry_of(c);
  const auto schedule = sim::schedule_odometry_faults(c.robots[0].odometry.faults, 0.0, 10.0, sim::derive_seed(7, "odometry_faults"));
  ASSERT_EQ(schedule.size(), 1u);
  ASSERT_EQ(faulty.size(), clean.size());
  int flipped = 0;
  for (std::size_t i = 1; i < clean.size(); ++i) {
    const world::Pose2 d = clean[i - 1].pose.between(clean[i].pose);
    const world::Pose2 f = faulty[i - 1].pose.between(faulty[i].pose);
    const bool inside = schedule[0].start <= clean[i].stamp && clean[i].stamp < schedule[0].end;
    const double sign = inside ? -1.0 : 1.0;
    EXPECT_NEAR(f.x, sign * d.x, 1e-9) << "t " << clean[i].stamp;
    EXPECT_NEAR(f.y, sign * d.y, 1e-9) << "t " << clean[i].stamp;
    EXPECT_NEAR(f.theta, sign * d.theta, 1e-9) << "t " << clean[i].stamp;
    flipped += inside && std::hypot(d.x, d.y) > 1e-4 ? 1 : 0;
  }
  EXPECT_GE(flipped, 30) << "3 s at 20 Hz, mostly driving";
}
