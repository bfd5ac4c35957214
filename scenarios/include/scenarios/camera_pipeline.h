#pragma once
// The camera half of a run (DESIGN.md: cameras::Pipeline): builds the
// simulator's camera sensors and turns their frames into detections,
//   CameraFrame -> MarkerDetector (pixels only) -> marker centre pixel
//               -> world::Detection on the floor (cameras::to_floor_detection).
// The detector is trained when the pipeline is built, from frames rendered
// with the known marker mask (cameras::render_training_frames), so nothing is
// labelled by hand. Analytic cameras (`detector: analytic`) emit detections
// from the simulator directly and pass through here only for their views.
//
// Back-projection uses each camera's TRUE parameters: self-calibration is a
// later issue and will substitute the estimated camera here.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cameras/marker_detector.h"
#include "cameras/scene_renderer.h"
#include "scenarios/scenario.h"
#include "scenarios/snapshot.h"
#include "world/measurements.h"

namespace sim {
class Simulator;
}

namespace scenarios {

struct CameraPipelineParams {
  int training_frames_per_camera = 12;  // rendered frames per rendered camera (about 20 ms each with masks)
};

class CameraPipeline {
 public:
  // Renderer and detector only when some camera uses detector: rendered.
  // Throws std::runtime_error if OSMesa cannot create a context.
  explicit CameraPipeline(const Scenario& scenario, const CameraPipelineParams& params = {});

  bool empty() const { return cameras_.empty(); }
  // Adds one sensor per camera (sim::add_cameras). Call once per simulator.
  void attach(sim::Simulator& simulator) const;

  // The marker detection in a rendered camera's frame, as a floor detection
  // stamped with the frame's time; nothing when the marker is not found.
  std::optional<world::Detection> detect(const world::CameraFrame& frame) const;
  // Follows camera_off / camera_on events (for the views' on flag).
  void on_event(const world::Event& event);
  // Each camera's visible floor (one view per outer boundary), greyed while off.
  std::vector<CameraView> views() const;

 private:
  struct Camera {
    sim::CameraConfig config;
    cameras::PinholeCamera camera;
    std::vector<std::vector<Eigen::Vector2d>> floor;  // outer boundaries of the visible floor, world frame
  };
  std::vector<Camera> cameras_;
  std::map<std::string, std::size_t> index_;  // camera id -> cameras_
  std::set<std::string> off_;
  double marker_height_ = 0.0;  // metres
  std::shared_ptr<cameras::SceneRenderer> renderer_;
  std::optional<cameras::MarkerDetector> detector_;
};

}  // namespace scenarios
