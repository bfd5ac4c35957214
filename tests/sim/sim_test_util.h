#pragma once
// Small worlds and helpers for the simulator tests.

#include <cmath>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/simulator.h"
#include "sim/stream_loop.h"

namespace sim_test {

// A closed 20 x 20 m room centred on the origin (walls 0.1 m thick on x, y = +-10).
inline world::WorldGeometry empty_room() {
  world::WorldGeometry w;
  w.name = "room";
  const double h = 10.0;
  w.walls = {{{-h, -h}, {h, -h}}, {{h, -h}, {h, h}}, {{h, h}, {-h, h}}, {{-h, h}, {-h, -h}}};
  return w;
}

// Everything exact: no laser or odometry noise, wheels reach their speed in one step.
inline sim::SimulatorConfig exact_config(world::WorldGeometry w, world::Pose2 start, double duration_s) {
  sim::SimulatorConfig c;
  c.world = std::move(w);
  c.robots[0].robot.start = start;
  c.robots[0].robot.max_wheel_acceleration = 1000.0;
  c.robots[0].laser.noise = {0.0, 0.0, 0.5, 0.0, 0.0};
  c.robots[0].odometry.model = sim::OdometryNoiseConfig::Model::kEncoders;
  c.robots[0].odometry.encoders.slip_sigma = 0.0;
  c.robots[0].odometry.encoders.ticks_per_revolution = 0;
  c.duration_s = duration_s;
  return c;
}

inline sim::ControllerConfig scripted(std::vector<sim::WheelSpeedSegment> segments) {
  sim::ControllerConfig c;
  c.type = sim::ControllerConfig::Type::kScripted;
  c.segments = std::move(segments);
  return c;
}

// A frame sensor that draws nothing: a 2 x 2 image whose first pixel is the
// robot's true x in decimetres (mod 256), so a test can check which scene it saw.
class FakeCamera : public sim::FrameSensor {
 public:
  FakeCamera(std::string id, double period, int* captures, double latency = 0.0)
      : id_(std::move(id)), period_(period), latency_(latency), captures_(captures) {}
  std::string id() const override { return id_; }
  double period_s() const override { return period_; }
  double latency_s() const override { return latency_; }
  std::optional<world::CameraFrame> capture(const sim::SceneState& scene) override {
    ++*captures_;
    world::CameraFrame f;
    f.stamp = -1.0;  // the simulator stamps it
    f.camera_id = id_;
    f.image = cv::Mat(2, 2, CV_8UC3, cv::Scalar(0, 0, 0));
    f.image.at<cv::Vec3b>(0, 0)[0] = static_cast<unsigned char>(std::lround(scene.robots.front().x * 10.0) % 256);
    return f;
  }

 private:
  std::string id_;
  double period_;
  double latency_;
  int* captures_;
};

// Runs the simulator to its end, calling `visit` for every measurement.
inline void run(sim::Simulator& s, const std::function<void(const world::Measurement&)>& visit = {}) {
  sim::for_each_measurement(s, [&](const world::Measurement& m) {
    if (visit) visit(m);
  });
}

}  // namespace sim_test
