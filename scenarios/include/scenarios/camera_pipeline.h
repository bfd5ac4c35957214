#pragma once
// The camera half of a run (DESIGN.md: cameras::Pipeline): builds the
// simulator's camera sensors and turns what they see into detections,
//   CameraFrame -> MarkerDetector (pixels only) -> MarkerObservation (MarkerFinding)
//   MarkerObservation (a frame's, an analytic camera's, a log's line)
//               -> world::Detection on the floor (to_detection), or a raster
//                  for the negative update when no marker was found.
// The detector is trained when the pipeline is built, from frames rendered
// with the known marker mask (cameras::render_training_frames), so nothing is
// labelled by hand. Analytic cameras (`detector: analytic`) emit marker
// observations from the simulator directly.
//
// Back-projection goes through each camera's model as the scenario names it
// (its `calibration` key): the simulator's true camera (`truth`, the
// default), or the camera from a calibration file (`dsmcl calibrate`) with
// the detection model learned there. With a calibrated camera the true
// parameters only render the frames and the detector's training frames;
// nothing that turns a pixel into a floor point reads them.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cameras/calibration_file.h"
#include "cameras/marker_detector.h"
#include "cameras/scene_renderer.h"
#include "localization/sensor/visibility_raster.h"
#include "scenarios/scenario.h"
#include "scenarios/snapshot.h"
#include "sim/source.h"
#include "world/measurements.h"

namespace sim {
class Simulator;
}

namespace scenarios {

struct CameraPipelineParams {
  int training_frames_per_camera = 12;  // rendered frames per rendered camera (about 20 ms each with masks)
  // The detector finds the robot in this share of frames where it is in view
  // (cameras/README.md: 99.5 % of 776 eligible frames): the negative update's rate.
  double detection_rate = 0.995;
  // ... for markers of at least this equivalent diameter (the same figures):
  // smaller ones are no evidence either way.
  double min_marker_diameter_px = 8.0;
};

class CameraPipeline {
 public:
  // Renderer and detector only when some camera uses detector: rendered.
  // Throws std::runtime_error if OSMesa cannot create a context.
  explicit CameraPipeline(const Scenario& scenario, const CameraPipelineParams& params = {});
  // The cameras of a calibration file and nothing else (a log's CAMDET /
  // CAMNODET lines): their models back-project, the map's occupied cells hide
  // the floor; nothing renders or detects.
  CameraPipeline(const cameras::CalibrationFile& file, std::shared_ptr<const world::OccupancyGrid> map,
                 const CameraPipelineParams& params = {});
  // Whether `camera_id` is one of its cameras.
  bool has(const std::string& camera_id) const { return index_.count(camera_id) != 0; }

  bool empty() const { return cameras_.empty(); }
  // Adds one sensor per camera (sim::add_cameras). Call once per simulator.
  void attach(sim::Simulator& simulator) const;

  // The marker in a rendered camera's frame (pixels only); nothing when not found.
  std::optional<cameras::MarkerDetection> find_marker(const world::CameraFrame& frame) const;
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
  std::optional<world::Detection> to_detection(const std::string& camera_id, const cameras::MarkerDetection& marker,
                                               double stamp) const;
  // Whether the camera's detections carry a learned covariance (a calibration
  // file), rather than the simulator's pixel noise (`calibration: truth`).
  bool learned_model(const std::string& camera_id) const;
  // Where the camera would see the robot's marker (through its model), with
  // the detector's detection rate: for negative updates. Null for an unknown camera.
  const localization::VisibilityRaster* raster(const std::string& camera_id) const;
  // A camera with `calibration: online` is unknown (no detections, no
  // raster, no view) until the run calibrates it: from then on its pixels go
  // through `calibration` and its learned detection model.
  void set_calibration(const std::string& camera_id, const cameras::CameraCalibration& calibration);
  // Follows camera_off / camera_on events (for the views' on flag).
  void on_event(const world::Event& event);
  // Each camera's visible floor (one view per outer boundary), greyed while off.
  std::vector<CameraView> views() const;

 private:
  struct Camera {
    cameras::CameraConfig config;
    cameras::PinholeCamera camera;  // the true camera: renders (a log's: its calibrated one)
    std::optional<cameras::CameraCalibration> calibration;  // what back-projects when given
    const cameras::PinholeCamera& model() const { return calibration ? calibration->camera : camera; }
    std::vector<std::vector<Eigen::Vector2d>> floor;  // outer boundaries of the visible floor, world frame
    std::shared_ptr<const localization::VisibilityRaster> raster;  // the marker plane in view
    bool pending = false;  // online and not calibrated yet
  };
  void add_camera(const cameras::CameraConfig& config, const cameras::PinholeCamera& true_camera,
                  std::optional<cameras::CameraCalibration> calibration);
  // The camera's visible floor and raster, through its model.
  void build_views(Camera& camera) const;
  CameraPipelineParams params_;
  std::shared_ptr<const world::OccupancyGrid> map_;
  world::WorldGeometry geometry_;  // what hides the floor from the cameras
  cameras::RobotAppearance robot_;
  std::vector<Camera> cameras_;
  std::map<std::string, std::size_t> index_;  // camera id -> cameras_
  std::set<std::string> off_;
  double marker_height_ = 0.0;  // metres
  std::shared_ptr<cameras::SceneRenderer> renderer_;
  std::optional<cameras::MarkerDetector> detector_;
  mutable double detection_s_ = 0.0;
};

// A source's stream with, after each rendered camera frame, what the
// pipeline's detector found in it (a world::MarkerObservation), so that every
// consumer takes a camera observation the same way whether it came from
// pixels, an analytic camera or a log's line.
class MarkerFinding : public sim::MeasurementSource {
 public:
  MarkerFinding(sim::MeasurementSource& frames, const CameraPipeline& pipeline)
      : frames_(frames), pipeline_(pipeline) {}
  std::optional<world::Measurement> next() override;
  std::string description() const override { return frames_.description(); }

 private:
  sim::MeasurementSource& frames_;
  const CameraPipeline& pipeline_;
  std::optional<world::CameraFrame> unexamined_;  // the frame just handed on (its pixels shared), examined next
};

}  // namespace scenarios
