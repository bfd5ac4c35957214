// Render and detection speed for the office scene (issue 5: >= 200 frames
// per second at 640 x 480). Run: build/tests/cameras_bench
// Counters: frames_per_second = iterations per wall second.

#include <benchmark/benchmark.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "cameras/calibration.h"
#include "cameras/marker_detector.h"
#include "cameras/scene_renderer.h"
#include "cameras/training.h"
#include "rig.h"

namespace {

using namespace cameras;

SceneRenderer& office_renderer() {
  static SceneRenderer renderer(rig::office());
  return renderer;
}

const MarkerDetector& detector() {
  static const MarkerDetector d =
      MarkerDetector::train(render_training_frames(office_renderer(), rig::office(), rig::office_cameras(), 6, 1));
  return d;
}

// The corridor camera (640 x 480, 70 degrees) with the robot moving through its view.
void render_office(benchmark::State& state, const PinholeCamera& cam) {
  SceneRenderer& renderer = office_renderer();
  DynamicScene scene;
  scene.robot = world::Pose2(3.0, 5.2, 0.0);
  renderer.render(cam, scene);  // the first frame compiles shaders: not measured
  for (auto _ : state) {
    scene.robot->x = 2.0 + 0.001 * static_cast<double>(state.iterations() % 3000);
    benchmark::DoNotOptimize(renderer.render(cam, scene).data);
  }
  state.counters["frames_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderOffice640x480(benchmark::State& state) { render_office(state, rig::office_cameras()[0]); }
BENCHMARK(BM_RenderOffice640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// With lens distortion: a larger canvas plus cv::remap.
void BM_RenderOffice640x480Distorted(benchmark::State& state) { render_office(state, rig::office_cameras()[1]); }
BENCHMARK(BM_RenderOffice640x480Distorted)->Unit(benchmark::kMillisecond)->UseRealTime();

// With sensor noise (3 levels): one saturating addition from a noise table.
void BM_RenderOffice640x480Noisy(benchmark::State& state) {
  RendererParams params;
  params.image_noise_stddev = 3.0;
  SceneRenderer renderer(rig::office(), params);
  const PinholeCamera cam = rig::office_cameras()[0];
  DynamicScene scene;
  scene.robot = world::Pose2(3.0, 5.2, 0.0);
  renderer.render(cam, scene);
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(cam, scene).data);
  state.counters["frames_per_second"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderOffice640x480Noisy)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderMarkerMask(benchmark::State& state) {
  const PinholeCamera cam = rig::office_cameras()[0];
  DynamicScene scene;
  scene.robot = world::Pose2(3.0, 5.2, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(office_renderer().render_marker_mask(cam, scene).data);
}
BENCHMARK(BM_RenderMarkerMask)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DetectMarker640x480(benchmark::State& state) {
  DynamicScene scene;
  scene.robot = world::Pose2(3.3, 5.2, 1.0);
  const cv::Mat frame = office_renderer().render(rig::office_cameras()[0], scene);
  const MarkerDetector& d = detector();
  for (auto _ : state) benchmark::DoNotOptimize(d.detect(frame));
}
BENCHMARK(BM_DetectMarker640x480)->Unit(benchmark::kMillisecond);

void BM_DetectMarkerNoRobot640x480(benchmark::State& state) {
  const cv::Mat frame = office_renderer().render(rig::office_cameras()[0], {});
  const MarkerDetector& d = detector();
  for (auto _ : state) benchmark::DoNotOptimize(d.detect(frame));
}
BENCHMARK(BM_DetectMarkerNoRobot640x480)->Unit(benchmark::kMillisecond);

// Baseline beside the detector: a plain HSV threshold of one colour (what
// DEPENDENCIES.md measured at 1.4-2.1 ms), no classifier, no shape checks.
void BM_HsvThresholdBaseline640x480(benchmark::State& state) {
  DynamicScene scene;
  scene.robot = world::Pose2(3.3, 5.2, 1.0);
  const cv::Mat frame = office_renderer().render(rig::office_cameras()[0], scene);
  cv::Mat hsv, mask;
  for (auto _ : state) {
    cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV);
    cv::inRange(hsv, cv::Scalar(140, 120, 60), cv::Scalar(160, 255, 255), mask);
    benchmark::DoNotOptimize(cv::moments(mask, true).m00);
  }
}
BENCHMARK(BM_HsvThresholdBaseline640x480)->Unit(benchmark::kMillisecond);

void BM_TrainDetector36Frames(benchmark::State& state) {
  const std::vector<LabelledFrame> frames =
      render_training_frames(office_renderer(), rig::office(), rig::office_cameras(), 6, 1);
  for (auto _ : state) benchmark::DoNotOptimize(MarkerDetector::train(frames));
}
BENCHMARK(BM_TrainDetector36Frames)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_VisibleFloorRegionOffice(benchmark::State& state) {
  const PinholeCamera cam = rig::office_cameras()[0];
  for (auto _ : state) benchmark::DoNotOptimize(cam.visible_floor_polygon(rig::office()).area());
}
BENCHMARK(BM_VisibleFloorRegionOffice)->Unit(benchmark::kMillisecond);

}  // namespace

// Calibration from 200 pairs (issue 32: Tsai's closed form, the joint Ceres
// refinement with the lens model chosen by held-out error, and the
// covariance): the corridor camera's floor seen on a 0.2 m grid, 0.5 px noise.
void BM_CalibrateTsai200(benchmark::State& state) {
  const cameras::PinholeCamera cam = rig::office_cameras()[0];
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  std::vector<cameras::CalibrationPair> pairs;
  for (double x = 1.0; x < 12.0 && pairs.size() < 200; x += 0.2)
    for (double y = 4.3; y < 6.2 && pairs.size() < 200; y += 0.2) {
      const Eigen::Vector3d p(x, y, 0.405);
      if (!cam.in_view(p)) continue;
      pairs.push_back({p, *cam.project(p) + Eigen::Vector2d(noise(rng), noise(rng))});
    }
  for (auto _ : state) benchmark::DoNotOptimize(cameras::calibrate_tsai(pairs, 640, 480));
  state.counters["pairs"] = static_cast<double>(pairs.size());
}
BENCHMARK(BM_CalibrateTsai200)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
