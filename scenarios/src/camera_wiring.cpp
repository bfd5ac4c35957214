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
  setup.robot = sc.sim.robots[0].robot.description;
  setup.seed = sc.seed;
  setup.file = sc.file;
  for (std::size_t k = 0; k < sc.sim.robots.size(); ++k) {
    if (k > 0) setup.teammates.push_back(sc.sim.robots[k].robot.description);
    setup.starts.push_back(sc.sim.robots[k].robot.start);
  }
  for (const RobotSpec& r : sc.robots) setup.cameras.insert(setup.cameras.end(), r.cameras.begin(), r.cameras.end());
  return setup;
}

void attach_cameras(const cameras::CameraPipeline& pipeline, sim::Simulator& simulator) {
  sim::add_cameras(simulator, pipeline.configs(), pipeline.renderer());
}

std::optional<world::Measurement> MarkerFinding::next() {
  if (unexamined_) {
    // Each robot's marker in turn (a mounted camera's own robot left out).
    const std::optional<std::size_t> host = pipeline_.mounted_on(unexamined_->camera_id);
    while (next_robot_ < pipeline_.robots() && host && *host == next_robot_) ++next_robot_;
    if (next_robot_ < pipeline_.robots()) {
      const std::size_t robot = next_robot_++;
      return world::MarkerObservation{unexamined_->stamp, unexamined_->camera_id,
                                      pipeline_.find_marker(*unexamined_, robot), robot};
    }
    unexamined_.reset();
  }
  std::optional<world::Measurement> m = frames_.next();
  if (m)
    if (const auto* frame = std::get_if<world::CameraFrame>(&*m)) {
      unexamined_ = *frame;
      next_robot_ = 0;
    }
  return m;
}

}  // namespace scenarios
