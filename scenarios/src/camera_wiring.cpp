#include "scenarios/camera_wiring.h"

#include <utility>

#include "sim/camera_sensors.h"
#include "sim/simulator.h"

namespace scenarios {

cameras::CameraSetup camera_setup(const Scenario& sc) {
  cameras::CameraSetup setup;
  setup.cameras = sc.cameras;
  setup.calibrations = sc.calibrations;
  setup.map = sc.map;
  setup.geometry = sc.geometry;
  setup.robot = sc.sim.robot.description;
  setup.seed = sc.seed;
  return setup;
}

void attach_cameras(const cameras::CameraPipeline& pipeline, sim::Simulator& simulator) {
  sim::add_cameras(simulator, pipeline.configs(), pipeline.renderer());
}

std::optional<world::Measurement> MarkerFinding::next() {
  if (unexamined_) {
    const world::CameraFrame frame = std::move(*unexamined_);
    unexamined_.reset();
    return world::MarkerObservation{frame.stamp, frame.camera_id, pipeline_.find_marker(frame)};
  }
  std::optional<world::Measurement> m = frames_.next();
  if (m)
    if (const auto* frame = std::get_if<world::CameraFrame>(&*m)) unexamined_ = *frame;
  return m;
}

}  // namespace scenarios
