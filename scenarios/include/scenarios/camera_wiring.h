#pragma once
// How a run's cameras are wired (cameras/ owns the cameras; DESIGN.md): the
// pipeline's setup read off a scenario, its cameras as the simulator's
// sensors, and its detector in the stream.

#include <optional>
#include <string>

#include "cameras/camera_pipeline.h"
#include "scenarios/scenario.h"
#include "sim/source.h"
#include "world/measurements.h"

namespace sim {
class Simulator;
}

namespace scenarios {

// The scenario's cameras, calibrations, map, world, robot and seed.
cameras::CameraSetup camera_setup(const Scenario& scenario);

// Adds one sensor per pipeline camera (sim::add_cameras), rendering through
// the pipeline's renderer. Call once per simulator.
void attach_cameras(const cameras::CameraPipeline& pipeline, sim::Simulator& simulator);

// A source's stream with, after each rendered camera frame, what the
// pipeline's detector found in it (a world::MarkerObservation; in a team one
// per robot, a mounted camera's own left out), so that every
// consumer takes a camera observation the same way whether it came from
// pixels, an analytic camera or a log's line. (A wrapped source rather than
// a consumer: docs/decisions/0034.)
class MarkerFinding : public sim::MeasurementSource {
 public:
  MarkerFinding(sim::MeasurementSource& frames, const cameras::CameraPipeline& pipeline)
      : frames_(frames), pipeline_(pipeline) {}
  std::optional<world::Measurement> next() override;
  std::string description() const override { return frames_.description(); }

 private:
  sim::MeasurementSource& frames_;
  const cameras::CameraPipeline& pipeline_;
  std::optional<world::CameraFrame> unexamined_;  // the frame just handed on (its pixels shared), examined next
  std::size_t next_robot_ = 0;                    // whose marker is looked for in it next
};

}  // namespace scenarios
