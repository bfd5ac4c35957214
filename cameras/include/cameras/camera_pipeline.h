#pragma once
// The camera half of a run (DESIGN.md: Pipeline): the cameras'
// detector and models, turning what they see into detections,
//   CameraFrame -> MarkerDetector (pixels only) -> a marker pixel (find_marker;
//                  scenarios::MarkerFinding puts it in the stream)
//   MarkerObservation (a frame's, an analytic camera's, a log's line)
//               -> world::Detection on the floor (to_detection), or a raster
//                  for the negative update when no marker was found.
// The detector is trained when the pipeline is built, from frames rendered
// with the known marker mask (render_training_frames), so nothing is
// labelled by hand. Analytic cameras (`detector: analytic`) emit marker
// observations from the simulator directly. The simulator renders through
// renderer() (scenarios::attach_cameras); nothing here knows a simulator.
//
// Back-projection goes through each camera's model as the scenario names it
// (its `calibration` key): the simulator's true camera (`truth`, the
// default), or the camera from a calibration file (`dsmcl calibrate`) with
// the detection model learned there. With a calibrated camera the true
// parameters only render the frames and the detector's training frames;
// nothing that turns a pixel into a floor point reads them.

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cameras/calibration_file.h"
#include "cameras/camera_config.h"
#include "cameras/marker_detector.h"
#include "cameras/relative_model.h"
#include "cameras/scene_renderer.h"
#include "world/geometry.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"
#include "world/robot_description.h"
#include "world/visibility_raster.h"

namespace cameras {

// What the pipeline needs of a run: its cameras and the world they look at.
struct CameraSetup {
  std::vector<CameraConfig> cameras;
  std::map<std::string, CameraCalibration> calibrations;  // by camera id: these back-project through the file's camera
  std::shared_ptr<const world::OccupancyGrid> map;         // the rasters' lattice
  world::WorldGeometry geometry;                           // what hides the floor (and what renders)
  world::RobotDescription robot;                           // the marker the detector looks for
  std::uint64_t seed = 0;                                  // the run's; the detector's stream derives from it
  // A team's other robots (robot k is teammates[k - 1]): each its own
  // marker, so each its own detector; and where each robot starts (the
  // first's too), where its mounted cameras' training frames are taken.
  std::vector<world::RobotDescription> teammates;
  std::vector<world::Pose2> starts;
  std::string file;  // the scenario's, for errors
};

// A robot-mounted camera saw another robot of the team: where, in the
// detector's frame (what the team's localizers weigh, eq. 8).
struct RobotSighting {
  double stamp = 0.0;  // capture
  std::string camera_id;
  std::size_t detector = 0, detected = 0;                    // robots of the team
  Eigen::Vector2d position = Eigen::Vector2d::Zero();        // metres, detector's frame (x forward, y left)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  // m^2, the camera's learned relative model
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

// One camera's visible floor (one ring of it), for pictures.
struct CameraView {
  std::string id;
  std::vector<Eigen::Vector2d> floor_polygon;  // world frame
  bool on = true;                              // camera_off / camera_on events
};

struct CameraPipelineParams {
  int training_frames_per_camera = 12;  // rendered frames per rendered camera (about 20 ms each with masks)
  // The detector finds the robot in this share of frames where it is in view
  // (cameras/README.md: 99.5 % of 776 eligible frames): the negative update's rate.
  double detection_rate = 0.995;
  // ... for markers of at least this equivalent diameter (the same figures):
  // smaller ones are no evidence either way.
  double min_marker_diameter_px = 8.0;
  int relative_pairs_per_camera = 60;  // a mounted camera's training frames per other robot (its relative model)
};

class CameraPipeline {
 public:
  // Renderer and detector only when some camera uses detector: rendered.
  // Throws std::runtime_error if OSMesa cannot create a context.
  explicit CameraPipeline(const CameraSetup& setup, const CameraPipelineParams& params = {});
  // The cameras of a calibration file and nothing else (a log's CAMDET /
  // CAMNODET lines): their models back-project, the map's occupied cells hide
  // the floor; nothing renders or detects.
  CameraPipeline(const CalibrationFile& file, std::shared_ptr<const world::OccupancyGrid> map,
                 const CameraPipelineParams& params = {});
  // Whether `camera_id` is one of its cameras.
  bool has(const std::string& camera_id) const { return index_.count(camera_id) != 0; }

  bool empty() const { return cameras_.empty(); }
  // Its cameras' configs, in the setup's order (the simulator's sensors).
  std::vector<CameraConfig> configs() const;
  // What renders the rendered cameras' frames (null when none renders).
  std::shared_ptr<SceneRenderer> renderer() const { return renderer_; }

  // The first robot's detector (null when no camera renders): what dsmcl
  // run --write-marker saves for a replay of the run's images.
  const MarkerDetector* detector() const { return detectors_.empty() ? nullptr : &detectors_.front(); }
  // Robot `robot`'s marker in a rendered camera's frame (pixels only);
  // nothing when not found.
  std::optional<MarkerDetection> find_marker(const world::CameraFrame& frame, std::size_t robot = 0) const;
  // How many robots' markers it looks for (the team's size).
  std::size_t robots() const { return std::max<std::size_t>(1, detectors_.size()); }
  // The robot a camera is mounted on, if it is.
  std::optional<std::size_t> mounted_on(const std::string& camera_id) const;
  // A mounted camera's marker pixel as a sighting in its robot's frame,
  // through its mount and learned relative model; nothing for a camera that
  // is not mounted or a ray that misses the marker's plane.
  std::optional<RobotSighting> to_sighting(const world::MarkerObservation& observation) const;
  // A mounted camera's relative model (null for any other camera).
  const RelativeDetectionModel* relative_model(const std::string& camera_id) const;
  // Wall seconds its renderer spent rendering so far (training frames included).
  double render_seconds() const { return renderer_ ? renderer_->render_seconds() : 0.0; }
  // Wall seconds find_marker spent so far.
  double detection_seconds() const { return detection_s_; }
  // The marker detection in a rendered camera's frame, as a floor detection
  // stamped with the frame's time; nothing when the marker is not found.
  std::optional<world::Detection> detect(const world::CameraFrame& frame) const;
  // The floor detection for a marker seen at `pixel` by camera `camera_id`
  // (a frame's, an analytic camera's or a log's CAMDET line), through the
  // camera's model; nothing for an unknown camera or a ray that misses.
  std::optional<world::Detection> to_detection(const std::string& camera_id, const MarkerDetection& marker,
                                               double stamp) const;
  // Whether the camera's detections carry a learned covariance (a calibration
  // file), rather than the simulator's pixel noise (`calibration: truth`).
  bool learned_model(const std::string& camera_id) const;
  // Where the camera would see the robot's marker (through its model), with
  // the detector's detection rate: for negative updates. Null for an unknown camera.
  const world::VisibilityRaster* raster(const std::string& camera_id) const;
  // A camera with `calibration: online` is unknown (no detections, no
  // raster, no view) until the run calibrates it: from then on its pixels go
  // through `calibration` and its learned detection model.
  void set_calibration(const std::string& camera_id, const CameraCalibration& calibration);
  // Follows camera_off / camera_on events (for the views' on flag).
  void on_event(const world::Event& event);
  // Each camera's visible floor (one view per outer boundary), greyed while off.
  std::vector<CameraView> views() const;

 private:
  struct Camera {
    CameraConfig config;
    PinholeCamera camera;  // the true camera: renders (a log's: its calibrated one)
    std::optional<CameraCalibration> calibration;  // what back-projects when given
    const PinholeCamera& model() const { return calibration ? calibration->camera : camera; }
    std::vector<std::vector<Eigen::Vector2d>> floor;  // outer boundaries of the visible floor, world frame
    std::shared_ptr<const world::VisibilityRaster> raster;  // the marker plane in view
    bool pending = false;  // online and not calibrated yet
    std::optional<RelativeDetectionModel> relative;  // a mounted camera's
  };
  void add_camera(const CameraConfig& config, const PinholeCamera& true_camera,
                  std::optional<CameraCalibration> calibration);
  // The camera's visible floor and raster, through its model.
  void build_views(Camera& camera) const;
  CameraPipelineParams params_;
  std::shared_ptr<const world::OccupancyGrid> map_;
  world::WorldGeometry geometry_;  // what hides the floor from the cameras
  RobotAppearance robot_;
  std::vector<Camera> cameras_;
  std::map<std::string, std::size_t> index_;  // camera id -> cameras_
  std::set<std::string> off_;
  double marker_height_ = 0.0;  // metres
  std::shared_ptr<SceneRenderer> renderer_;
  std::vector<MarkerDetector> detectors_;  // one per robot of the team, by index
  mutable double detection_s_ = 0.0;
};

// A marker detector trained as a simulated run trains its own (rendered
// frames with their true marker masks, params.training_frames_per_camera
// per camera), for a log's cameras, which have no scene of their own: the
// calibration file's cameras looking at the map's occupied cells as walls
// (world::geometry_from_grid), the default robot's marker at the file's
// marker height, no image noise. Deterministic in `seed`. Throws
// std::runtime_error if OSMesa cannot create a context.
MarkerDetector train_detector_for_log(const CalibrationFile& file, const world::OccupancyGrid& map, std::uint64_t seed,
                                      const CameraPipelineParams& params = {});

}  // namespace cameras
