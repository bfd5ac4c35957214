#pragma once
// The simulator's virtual cameras, built from a scenario's CameraConfig:
//   RenderedCamera (FrameSensor): the camera's view of the scene (a mounted
//     camera's: from its robot's pose, the robot itself left out) rendered
//     with cameras::SceneRenderer (one renderer shared by all cameras of a
//     run), plus optional per-camera image noise. Frames carry pixels only;
//     finding the marker in them is the scenario's camera pipeline's job.
//   AnalyticCamera (DetectionSensor): `detector: analytic`, no pixels: the
//     true marker centre projected with the true camera plus seeded pixel
//     noise (cameras::AnalyticDetector), as a marker observation (the
//     camera pipeline back-projects it as it does a rendered frame's).
// Each camera's randomness: its own engine seeded derive_seed(seed, "camera:" + id).

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "cameras/analytic_detector.h"
#include "cameras/scene.h"
#include "cameras/scene_renderer.h"
#include "cameras/camera_config.h"
#include "sim/config.h"
#include "sim/frame_sensor.h"

namespace sim {

class Simulator;

// How cameras draw the robot: its description (RobotConfig::description).
cameras::RobotAppearance robot_appearance(const RobotConfig& robot);
// The moving part of a scene as the renderer takes it (robot k in
// appearance k), `without` the robot a mounted camera sits on.
cameras::DynamicScene dynamic_scene(const SceneState& scene, std::optional<std::size_t> without = std::nullopt);

class RenderedCamera : public FrameSensor {
 public:
  // `renderer` is shared with the run's other cameras; not thread-safe.
  RenderedCamera(const cameras::CameraConfig& config, std::shared_ptr<cameras::SceneRenderer> renderer,
                 std::uint64_t scenario_seed);
  std::string id() const override { return config_.id; }
  double period_s() const override { return 1.0 / config_.rate_hz; }
  double latency_s() const override { return config_.latency_s; }
  std::optional<world::CameraFrame> capture(const SceneState& scene) override;

 private:
  cameras::CameraConfig config_;
  cameras::PinholeCamera camera_;
  std::shared_ptr<cameras::SceneRenderer> renderer_;
  // Image noise: a table of Gaussian samples drawn once, read from a random
  // offset per frame (a fresh draw per pixel would cost more than the render).
  cv::RNG noise_rng_;
  cv::Mat noise_table_;  // 1 x N, CV_16S, N >= 4 x the frame's samples
};

class AnalyticCamera : public DetectionSensor {
 public:
  AnalyticCamera(const cameras::CameraConfig& config, const world::WorldGeometry& world, const cameras::RobotAppearance& robot,
                 std::uint64_t scenario_seed);
  std::string id() const override { return config_.id; }
  double period_s() const override { return 1.0 / config_.rate_hz; }
  double latency_s() const override { return config_.latency_s; }
  std::optional<world::MarkerObservation> detect(const SceneState& scene) override;

 private:
  cameras::CameraConfig config_;
  cameras::PinholeCamera camera_;
  cameras::AnalyticDetector detector_;
  std::mt19937_64 miss_rng_;  // its own engine: a miss rate leaves the pixel noise's draws as they were
};

// Adds one sensor per camera to `simulator` (switched off when !enabled).
// `renderer` may be null only when no camera uses detector: rendered.
void add_cameras(Simulator& simulator, const std::vector<cameras::CameraConfig>& cameras,
                 const std::shared_ptr<cameras::SceneRenderer>& renderer);

}  // namespace sim
