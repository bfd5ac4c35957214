// The simulator's virtual cameras (sim/camera_sensors.h): rendered frames at
// the camera's rate, none while the camera is off, analytic detections at the
// robot's true position, seeded image noise.
#include "sim/camera_sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <opencv2/core.hpp>

#include "sim/example_scenes.h"
#include "sim/simulator.h"
#include "sim_test_util.h"

namespace {

// Office (office_patrol_config): on the corridor's south wall at x = 4, 2.4 m
// up, looking down across the corridor. Small frames keep the test quick.
cameras::CameraConfig hall_camera(cameras::CameraConfig::Detector detector) {
  cameras::CameraConfig c;
  c.id = "hall";
  c.pose = cameras::CameraPose::look_at({4.0, 4.3, 2.4}, {4.0, 5.8, 0.0});
  c.intrinsics = cameras::CameraIntrinsics::from_hfov(320, 240, M_PI / 2.0);
  c.rate_hz = 5.0;
  c.detector = detector;
  return c;
}

std::shared_ptr<cameras::SceneRenderer> renderer_for(const sim::SimulatorConfig& c) {
  cameras::RendererParams p;
  p.robot = sim::robot_appearance(c.robots[0].robot);
  return std::make_shared<cameras::SceneRenderer>(c.world, p);
}

// Pixels in the marker's front colour (magenta, BGR ~ (235, 20, 235) shaded).
int magenta_pixels(const cv::Mat& bgr) {
  int n = 0;
  for (int v = 0; v < bgr.rows; ++v)
    for (int u = 0; u < bgr.cols; ++u) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(v, u);
      n += p[0] > 120 && p[2] > 120 && p[1] < 60;
    }
  return n;
}

}  // namespace

TEST(RenderedCamera, FramesAtItsRateAndNoneWhileOff) {
  sim::SimulatorConfig c = sim::office_patrol_config(3, 4.0);
  c.events.push_back({1.0, sim::EventConfig::Kind::kCameraOff, {}, "hall"});
  c.events.push_back({2.0, sim::EventConfig::Kind::kCameraOn, {}, "hall"});
  sim::Simulator s(c);
  sim::add_cameras(s, {hall_camera(cameras::CameraConfig::Detector::kRendered)}, renderer_for(c));
  std::vector<double> stamps;
  cv::Mat last;
  sim_test::run(s, [&](const world::Measurement& m) {
    if (auto f = std::get_if<world::CameraFrame>(&m)) {
      stamps.push_back(f->stamp);
      EXPECT_EQ(f->camera_id, "hall");
      EXPECT_EQ(f->image.type(), CV_8UC3);
      EXPECT_EQ(f->image.size(), cv::Size(320, 240));
      last = f->image;
    }
  });
  // 5 Hz from t = 0; off at 1.0 (that step's frame is already suppressed), on again at 2.0.
  const std::vector<double> expected{0.0, 0.2, 0.4, 0.6, 0.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.2, 3.4, 3.6, 3.8, 4.0};
  ASSERT_EQ(stamps.size(), expected.size());
  for (std::size_t i = 0; i < stamps.size(); ++i) EXPECT_NEAR(stamps[i], expected[i], 1e-9) << i;
  // At t = 4 the robot (from x = 1.0 at 0.4 m/s) is in the middle of the view: its marker is drawn.
  EXPECT_GT(magenta_pixels(last), 20);
}

TEST(RenderedCamera, DisabledCameraStartsOff) {
  sim::SimulatorConfig c = sim::office_patrol_config(3, 1.0);
  c.events.push_back({0.5, sim::EventConfig::Kind::kCameraOn, {}, "hall"});
  sim::Simulator s(c);
  cameras::CameraConfig cam = hall_camera(cameras::CameraConfig::Detector::kRendered);
  cam.enabled = false;
  sim::add_cameras(s, {cam}, renderer_for(c));
  std::vector<double> stamps;
  sim_test::run(s, [&](const world::Measurement& m) {
    if (auto f = std::get_if<world::CameraFrame>(&m)) stamps.push_back(f->stamp);
  });
  ASSERT_EQ(stamps.size(), 3u);  // 0.6, 0.8, 1.0
  EXPECT_NEAR(stamps.front(), 0.6, 1e-9);
}

TEST(RenderedCamera, ImageNoiseIsSeededAndHasTheGivenSpread) {
  const sim::SimulatorConfig c = sim::office_patrol_config(3, 0.0);
  cameras::CameraConfig cam = hall_camera(cameras::CameraConfig::Detector::kRendered);
  cam.image_noise = 3.0;
  auto renderer = renderer_for(c);
  const sim::SceneState scene = sim::Simulator(c).scene();
  sim::RenderedCamera a(cam, renderer, 3), b(cam, renderer, 3), other_seed(cam, renderer, 4);
  const cv::Mat fa = a.capture(scene)->image, fb = b.capture(scene)->image, fc = other_seed.capture(scene)->image;
  EXPECT_EQ(cv::norm(fa, fb, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(fa, fc, cv::NORM_INF), 0.0);
  // Against the clean render: about 3 levels standard deviation (a few saturated pixels aside).
  const cv::Mat clean = renderer->render(cam.camera(), sim::dynamic_scene(scene));
  cv::Mat diff;
  cv::subtract(fa, clean, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(stddev[0], 3.0, 0.3);
  EXPECT_NEAR(mean[0], 0.0, 0.2);
}

TEST(AnalyticCamera, MarkerPixelsOfTheTruePositionWhileInView) {
  sim::SimulatorConfig c = sim::office_patrol_config(3, 12.0);
  sim::Simulator s(c);
  cameras::CameraConfig cam = hall_camera(cameras::CameraConfig::Detector::kAnalytic);
  cam.pixel_noise_px = 0.3;
  sim::add_cameras(s, {cam}, nullptr);
  const double marker_height = sim::robot_appearance(c.robots[0].robot).marker_height();
  world::Pose2 truth;
  int detections = 0, frames = 0;
  double worst = 0.0;
  sim_test::run(s, [&](const world::Measurement& m) {
    if (auto g = std::get_if<world::GroundTruth>(&m)) truth = g->pose;
    if (std::holds_alternative<world::CameraFrame>(m)) ++frames;
    if (auto d = std::get_if<world::MarkerObservation>(&m)) {
      ++detections;
      EXPECT_EQ(d->camera_id, "hall");
      EXPECT_NEAR(std::fmod(d->stamp + 1e-9, 0.2), 0.0, 1e-6);  // on the 5 Hz grid
      ASSERT_TRUE(d->marker.has_value());  // only the robot seen is reported
      // The pixel through the true camera lands on the robot.
      const auto floor = cam.camera().back_project_to_plane(d->marker->centre, marker_height);
      ASSERT_TRUE(floor.has_value());
      worst = std::max(worst, (floor->head<2>() - truth.translation()).norm());
    }
  });
  EXPECT_EQ(frames, 0);  // no pixels on the analytic path
  // The robot (0.4 m/s from x = 1) crosses the view (x about 1.5..6.5 along
  // y = 5.2) in about 12 s; seen for most of it, never outside it.
  EXPECT_GT(detections, 20);
  EXPECT_LE(detections, 61);
  // 0.3 px at about 3 m with f = 160 px is about 6 mm; 5 sigma.
  EXPECT_LT(worst, 0.06);
}

// miss_rate drops that share of the detections (its own engine: the ones kept
// are the same detections, the same noise, as without it).
TEST(AnalyticCamera, MissRateDropsThatShareOfDetections) {
  auto detections_of = [](double miss_rate) {
    sim::SimulatorConfig c = sim::office_patrol_config(3, 12.0);
    sim::Simulator s(c);
    cameras::CameraConfig cam = hall_camera(cameras::CameraConfig::Detector::kAnalytic);
    cam.miss_rate = miss_rate;
    sim::add_cameras(s, {cam}, nullptr);
    std::map<double, Eigen::Vector2d> seen;
    sim_test::run(s, [&](const world::Measurement& m) {
      if (auto d = std::get_if<world::MarkerObservation>(&m)) seen.emplace(d->stamp, d->marker->centre);
    });
    return seen;
  };
  const auto all = detections_of(0.0);
  const auto kept = detections_of(0.5);
  ASSERT_GT(all.size(), 20u);
  // Binomial(n, 0.5): within about 3.5 sigma.
  const double n = static_cast<double>(all.size());
  EXPECT_NEAR(static_cast<double>(kept.size()), 0.5 * n, 3.5 * std::sqrt(0.25 * n));
  EXPECT_LT(kept.size(), all.size());
  for (const auto& [stamp, position] : kept) {
    ASSERT_EQ(all.count(stamp), 1u) << stamp;
    EXPECT_EQ(all.at(stamp), position) << stamp;
  }
}
