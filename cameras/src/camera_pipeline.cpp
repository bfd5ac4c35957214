#include "cameras/camera_pipeline.h"

#include <cassert>
#include <chrono>
#include <cmath>
#include <vector>

#include "cameras/analytic_detector.h"
#include "cameras/detection_model.h"
#include "cameras/floor_detection.h"
#include "cameras/training.h"
#include "cameras/visibility.h"
#include "world/input_error.h"
#include "world/random.h"

namespace cameras {
namespace {

bool rendered(const cameras::CameraConfig& c) { return c.detector == cameras::CameraConfig::Detector::kRendered; }

// The camera's own image noise on its training frames, so the detector
// learns the colours it will see (drawn from the detector's engine, not the
// camera's, so training does not shift the run's frame noise).
void add_image_noise(std::vector<cameras::LabelledFrame>& frames, double stddev, cv::RNG& rng) {
  if (stddev <= 0.0) return;
  for (auto& f : frames) {
    cv::Mat noise(f.image.size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, stddev);
    cv::add(f.image, noise, f.image, cv::noArray(), CV_8U);
  }
}

}  // namespace

void CameraPipeline::add_camera(const cameras::CameraConfig& config, const cameras::PinholeCamera& true_camera,
                                std::optional<cameras::CameraCalibration> calibration) {
  Camera cam{config, true_camera, std::move(calibration), {}, nullptr, false, std::nullopt};
  // Online: unknown until the run calibrates it (set_calibration).
  cam.pending = config.calibration_online && !cam.calibration;
  // A mounted camera moves: no fixed view of the floor, no raster.
  if (!cam.pending && !config.mounted_on) build_views(cam);
  index_[config.id] = cameras_.size();
  if (!config.enabled) off_.insert(config.id);
  cameras_.push_back(std::move(cam));
}

void CameraPipeline::build_views(Camera& cam) const {
  // The floor the robot believes the camera sees: through its model.
  cam.floor = cameras::visible_floor_region(cam.model(), geometry_).outer;
  cameras::VisibleFloorParams marker_plane;
  marker_plane.plane_height = marker_height_;
  const cameras::FloorRegion view = cameras::visible_floor_region(cam.model(), geometry_, marker_plane);
  world::VisibilityRasterParams rp;
  rp.detection_rate = params_.detection_rate;
  // Where the detector finds the robot at its measured rate
  // (cameras/README.md: frames with >= 80 % of the marker in view and an
  // equivalent diameter of >= 8 px). Near the edge of the region a robot that
  // is there is often not found, and far away its marker is too small:
  // counting that as evidence against it would push the belief out of view.
  const double margin = robot_.marker.radius + 0.05;  // metres
  const cameras::PinholeCamera& model = cam.model();
  const cameras::RobotAppearance& robot = robot_;
  const double min_diameter_px = params_.min_marker_diameter_px;
  const auto detectable = [&view, &model, &robot, margin, min_diameter_px](const Eigen::Vector2d& p) {
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4.0;
      if (!view.contains(p + margin * Eigen::Vector2d(std::cos(a), std::sin(a)))) return 0.0;
    }
    const auto diameter = cameras::marker_diameter_px(model, robot, {p.x(), p.y(), 0.0});
    return diameter && *diameter >= min_diameter_px ? 1.0 : 0.0;
  };
  cam.raster = std::make_shared<const world::VisibilityRaster>(cam.config.id, view.outer, view.holes, *map_,
                                                                      rp, detectable);
}

void CameraPipeline::set_calibration(const std::string& camera_id, const cameras::CameraCalibration& calibration) {
  const auto it = index_.find(camera_id);
  if (it == index_.end()) return;
  Camera& cam = cameras_[it->second];
  cam.calibration = calibration;
  cam.pending = false;
  build_views(cam);
}

CameraPipeline::CameraPipeline(const cameras::CalibrationFile& file, std::shared_ptr<const world::OccupancyGrid> map,
                               const CameraPipelineParams& params)
    : params_(params), map_(std::move(map)), robot_() {
  marker_height_ = file.marker_height;
  robot_.body_height = marker_height_ - world::RobotDescription::kMarkerLift;  // marker_height(): the file's plane
  // The map's occupied cells as walls: what hides the floor from a camera.
  geometry_ = world::geometry_from_grid(*map_);
  for (const auto& c : file.cameras) {
    cameras::CameraConfig config;
    config.id = c.name;
    config.detector = cameras::CameraConfig::Detector::kAnalytic;  // nothing to render: a log's pixels
    add_camera(config, c.camera, c);
  }
}

CameraPipeline::CameraPipeline(const CameraSetup& sc, const CameraPipelineParams& params)
    : params_(params), map_(sc.map), geometry_(sc.geometry), robot_(sc.robot) {
  marker_height_ = robot_.marker_height();
  bool any_rendered = false;
  for (const auto& c : sc.cameras) {
    std::optional<cameras::CameraCalibration> calibration;
    if (const auto it = sc.calibrations.find(c.id); it != sc.calibrations.end()) calibration = it->second;
    add_camera(c, c.camera(), calibration);
    any_rendered = any_rendered || rendered(c);
  }
  if (!any_rendered) return;

  cameras::RendererParams rp;
  rp.robot = robot_;
  rp.teammates = sc.teammates;
  renderer_ = std::make_shared<cameras::SceneRenderer>(sc.geometry, rp);
  // Where each camera stands for its training frames: a fixed one where it
  // is, a mounted one on its robot at the robot's start.
  auto training_camera = [&](const Camera& c) {
    if (!c.config.mounted_on) return c.camera;
    const std::size_t host = *c.config.mounted_on;
    const world::Pose2 start = host < sc.starts.size() ? sc.starts[host] : world::Pose2();
    return cameras::PinholeCamera(c.config.intrinsics, cameras::mounted_pose(c.config.pose, start));
  };
  for (std::size_t robot = 0; robot <= sc.teammates.size(); ++robot) {
    // The first robot's detector from the seed's "detector" stream, as a lone robot's always was.
    const std::uint64_t seed =
        world::derive_seed(sc.seed, robot == 0 ? std::string("detector") : "detector:" + std::to_string(robot));
    cv::RNG noise(seed);
    std::vector<cameras::LabelledFrame> training;
    for (const Camera& c : cameras_) {
      if (!rendered(c.config) || (c.config.mounted_on && *c.config.mounted_on == robot)) continue;
      std::vector<cameras::LabelledFrame> frames = cameras::render_training_frames(
          *renderer_, sc.geometry, {training_camera(c)}, params.training_frames_per_camera,
          world::derive_seed(seed, "training:" + c.config.id), robot);
      add_image_noise(frames, c.config.image_noise, noise);
      training.insert(training.end(), frames.begin(), frames.end());
    }
    detectors_.push_back(cameras::MarkerDetector::train(training, {}, seed));
  }
  // Each mounted camera's relative model, from pairs of every other robot.
  for (Camera& c : cameras_) {
    if (!c.config.mounted_on || !rendered(c.config)) continue;
    const std::size_t host = *c.config.mounted_on;
    std::vector<cameras::RelativePair> pairs;
    for (std::size_t robot = 0; robot < detectors_.size(); ++robot) {
      if (robot == host) continue;
      const std::vector<world::Pose2> hosts{host < sc.starts.size() ? sc.starts[host] : world::Pose2()};
      const auto some = cameras::render_relative_pairs(
          *renderer_, detectors_[robot], sc.geometry, c.camera, hosts, robot, params.relative_pairs_per_camera,
          world::derive_seed(sc.seed, "relative:" + c.config.id + ":" + std::to_string(robot)));
      pairs.insert(pairs.end(), some.begin(), some.end());
    }
    if (pairs.size() < 10)
      throw world::InputError(sc.file, 0, "", "camera '" + c.config.id + "' on robot " + std::to_string(host) +
                                                  ": its detector found another robot's marker in " +
                                                  std::to_string(pairs.size()) +
                                                  " training frames, at least 10 are needed (does it see the floor "
                                                  "a few metres ahead? check its pitch and height)");
    c.relative = cameras::fit_relative_model(pairs);
  }
}

std::vector<CameraConfig> CameraPipeline::configs() const {
  std::vector<CameraConfig> configs;
  for (const Camera& c : cameras_) configs.push_back(c.config);
  return configs;
}

std::optional<cameras::MarkerDetection> CameraPipeline::find_marker(const world::CameraFrame& frame,
                                                                    std::size_t robot) const {
  if (index_.count(frame.camera_id) == 0 || robot >= detectors_.size()) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  std::optional<cameras::MarkerDetection> marker = detectors_[robot].detect(frame.image);
  detection_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return marker;
}

std::optional<world::Detection> CameraPipeline::detect(const world::CameraFrame& frame) const {
  const auto marker = find_marker(frame);
  if (!marker) return std::nullopt;
  return to_detection(frame.camera_id, *marker, frame.stamp);
}

std::optional<world::Detection> CameraPipeline::to_detection(const std::string& camera_id,
                                                             const cameras::MarkerDetection& marker,
                                                             double stamp) const {
  const auto it = index_.find(camera_id);
  if (it == index_.end()) return std::nullopt;
  const Camera& c = cameras_[it->second];
  if (c.pending) return std::nullopt;  // online, not calibrated yet: its pixels mean nothing to the filter
  if (!c.calibration)
    return cameras::to_floor_detection(c.camera, marker, marker_height_, c.config.pixel_noise_px, stamp, camera_id);
  // A calibrated camera: its own model and the detection model learned with it.
  const cameras::PinholeCamera& model = c.calibration->camera;
  const auto sample = cameras::make_detection_sample(model, marker.centre, marker_height_, Eigen::Vector2d::Zero());
  if (!sample) return std::nullopt;
  const cameras::Gaussian2 error = c.calibration->detection_model.error(sample->jacobian);
  world::Detection d;
  d.stamp = stamp;
  d.camera_id = camera_id;
  d.position = sample->detected - error.mean;
  d.covariance = error.covariance;
  d.pixel = marker.centre;
  return d;
}

std::optional<std::size_t> CameraPipeline::mounted_on(const std::string& camera_id) const {
  const auto it = index_.find(camera_id);
  return it == index_.end() ? std::nullopt : cameras_[it->second].config.mounted_on;
}

const RelativeDetectionModel* CameraPipeline::relative_model(const std::string& camera_id) const {
  const auto it = index_.find(camera_id);
  return it == index_.end() || !cameras_[it->second].relative ? nullptr : &*cameras_[it->second].relative;
}

std::optional<RobotSighting> CameraPipeline::to_sighting(const world::MarkerObservation& o) const {
  const auto it = index_.find(o.camera_id);
  if (it == index_.end() || !o.marker) return std::nullopt;
  const Camera& c = cameras_[it->second];
  if (!c.config.mounted_on || !c.relative) return std::nullopt;
  const auto position = relative_position(c.camera, o.marker->centre, marker_height_);
  if (!position) return std::nullopt;
  RobotSighting s;
  s.stamp = o.stamp;
  s.camera_id = o.camera_id;
  s.detector = *c.config.mounted_on;
  s.detected = o.robot;
  s.position = *position;
  s.covariance = c.relative->covariance(*position);
  s.pixel = o.marker->centre;
  return s;
}

bool CameraPipeline::learned_model(const std::string& camera_id) const {
  const auto it = index_.find(camera_id);
  return it != index_.end() && cameras_[it->second].calibration.has_value();
}

const world::VisibilityRaster* CameraPipeline::raster(const std::string& camera_id) const {
  const auto it = index_.find(camera_id);
  return it == index_.end() ? nullptr : cameras_[it->second].raster.get();
}

void CameraPipeline::on_event(const world::Event& event) {
  if (index_.count(event.source) == 0) return;
  if (event.kind == "camera_off") off_.insert(event.source);
  else if (event.kind == "camera_on") off_.erase(event.source);
}

std::vector<CameraView> CameraPipeline::views() const {
  std::vector<CameraView> out;
  for (const Camera& c : cameras_)
    for (const auto& ring : c.floor) out.push_back({c.config.id, ring, off_.count(c.config.id) == 0});
  // An online camera not calibrated yet has no view of its own: none drawn.
  return out;
}

MarkerDetector train_detector_for_log(const CalibrationFile& file, const world::OccupancyGrid& map, std::uint64_t seed,
                                      const CameraPipelineParams& params) {
  RendererParams rp;
  rp.robot.body_height = file.marker_height - world::RobotDescription::kMarkerLift;  // marker_height(): the file's plane
  const world::WorldGeometry geometry = world::geometry_from_grid(map);
  SceneRenderer renderer(geometry, rp);
  std::vector<LabelledFrame> training;
  for (const CameraCalibration& c : file.cameras) {
    const std::vector<LabelledFrame> frames = render_training_frames(
        renderer, geometry, {c.camera}, params.training_frames_per_camera, world::derive_seed(seed, "training:" + c.name));
    training.insert(training.end(), frames.begin(), frames.end());
  }
  return MarkerDetector::train(training, {}, seed);
}

}  // namespace cameras
