#include "sim/camera_sensors.h"

#include <algorithm>
#include <cassert>

#include "world/random.h"
#include "sim/seeding.h"
#include "sim/simulator.h"

namespace sim {

cameras::RobotAppearance robot_appearance(const RobotConfig& robot) { return robot.description; }

cameras::DynamicScene dynamic_scene(const SceneState& scene, std::optional<std::size_t> without) {
  cameras::DynamicScene d;
  // Robot k wears appearance k (RendererParams::robot, then its teammates).
  for (std::size_t k = 0; k < scene.robots.size(); ++k) {
    if (without && *without == k) continue;
    if (k == 0) d.robot = scene.robots[k];
    else d.others.push_back({scene.robots[k], k});
  }
  for (const ObstacleState& o : scene.obstacles) {
    cameras::MovingObstacle m;
    m.shape = o.shape == ObstacleConfig::Shape::kBox ? cameras::MovingObstacle::Shape::box
                                                      : cameras::MovingObstacle::Shape::cylinder;
    m.pose = o.pose;
    m.radius = o.radius;
    m.size = o.size;
    m.height = o.height;
    m.color = o.color;
    d.obstacles.push_back(m);
  }
  return d;
}

RenderedCamera::RenderedCamera(const cameras::CameraConfig& config, std::shared_ptr<cameras::SceneRenderer> renderer,
                               std::uint64_t scenario_seed)
    : config_(config),
      camera_(config.camera()),
      renderer_(std::move(renderer)),
      noise_rng_(derive_seed(scenario_seed, "camera:" + config.id)) {
  assert(renderer_ != nullptr && config_.detector == cameras::CameraConfig::Detector::kRendered);
  if (config_.image_noise > 0.0) {
    const int samples = config_.intrinsics.width * config_.intrinsics.height * 3;
    noise_table_.create(1, 4 * samples, CV_16S);
    noise_rng_.fill(noise_table_, cv::RNG::NORMAL, 0.0, config_.image_noise);
  }
}

std::optional<world::CameraFrame> RenderedCamera::capture(const SceneState& scene) {
  world::CameraFrame frame;
  frame.stamp = scene.stamp;
  frame.camera_id = config_.id;
  if (config_.mounted_on) {
    // From where its robot is now, without the robot it sits on.
    const std::size_t host = *config_.mounted_on;
    const cameras::PinholeCamera camera(config_.intrinsics, cameras::mounted_pose(config_.pose, scene.robots.at(host)));
    frame.image = renderer_->render(camera, dynamic_scene(scene, host));
  } else {
    frame.image = renderer_->render(camera_, dynamic_scene(scene));
  }
  if (!noise_table_.empty()) {
    const int n = frame.image.rows * frame.image.cols * 3;
    const int offset = noise_rng_.uniform(0, noise_table_.cols - n);
    const cv::Mat noise(frame.image.rows, frame.image.cols, CV_16SC3,
                        const_cast<std::int16_t*>(noise_table_.ptr<std::int16_t>()) + offset);
    cv::add(frame.image, noise, frame.image, cv::noArray(), CV_8U);  // saturating
  }
  return frame;
}

AnalyticCamera::AnalyticCamera(const cameras::CameraConfig& config, const world::WorldGeometry& world,
                               const cameras::RobotAppearance& robot, std::uint64_t scenario_seed)
    : config_(config),
      camera_(config.camera()),
      detector_(world, robot, cameras::AnalyticDetectorParams{config.pixel_noise_px, 8.0, 0.8},
                derive_seed(scenario_seed, "camera:" + config.id)),
      miss_rng_(derive_seed(scenario_seed, "camera_miss:" + config.id)) {
  assert(config_.detector == cameras::CameraConfig::Detector::kAnalytic);
}

std::optional<world::MarkerObservation> AnalyticCamera::detect(const SceneState& scene) {
  const auto marker = detector_.detect(camera_, scene.robots.front());
  if (!marker) return std::nullopt;
  if (config_.miss_rate > 0.0 && world::uniform01(miss_rng_) < config_.miss_rate) return std::nullopt;
  // The pixel alone, as a detector reports it (no size: there are no pixels
  // to measure one from); the camera pipeline back-projects it through the
  // camera's model like a rendered frame's.
  return world::MarkerObservation{scene.stamp, config_.id, world::MarkerPixel{marker->centre, 0.0, 1.0}};
}

void add_cameras(Simulator& simulator, const std::vector<cameras::CameraConfig>& cameras,
                 const std::shared_ptr<cameras::SceneRenderer>& renderer) {
  const cameras::RobotAppearance robot = robot_appearance(simulator.config().robots.front().robot);
  for (const cameras::CameraConfig& c : cameras) {
    if (c.detector == cameras::CameraConfig::Detector::kRendered)
      simulator.add_frame_sensor(std::make_unique<RenderedCamera>(c, renderer, simulator.config().seed), c.enabled);
    else
      simulator.add_detection_sensor(
          std::make_unique<AnalyticCamera>(c, simulator.config().world, robot, simulator.config().seed), c.enabled);
  }
}

}  // namespace sim
