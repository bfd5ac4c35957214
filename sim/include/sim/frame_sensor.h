#pragma once
// The hook for virtual cameras (cameras issue): a sensor that produces a
// frame at its own rate from the current scene. The simulator only knows
// this interface; sim/camera_sensors.h implements it with cameras/'s OSMesa
// renderer, and the scenario runner adds those (sim::add_cameras).

#include <optional>
#include <string>
#include <vector>

#include "sim/config.h"
#include "world/measurements.h"
#include "world/pose2.h"

namespace sim {

// A moving obstacle as a camera would draw it.
struct ObstacleState {
  std::string name;
  ObstacleConfig::Shape shape = ObstacleConfig::Shape::kCircle;
  world::Pose2 pose;                // world frame; yaw of a box
  double radius = 0.0;              // metres (circle)
  Eigen::Vector2d size{0.0, 0.0};   // metres (box), along its own x and y
  double height = 0.0;              // metres
  world::Color color;
};

// Everything that moves, at one instant (the static world is in SimulatorConfig::world).
struct SceneState {
  double stamp = 0.0;   // seconds, simulated time
  std::vector<world::Pose2> robots;  // the team's true poses (world frame), in the team's order
  std::vector<ObstacleState> obstacles;
};

class FrameSensor {
 public:
  virtual ~FrameSensor() = default;
  // The camera id used in CameraFrame::camera_id and in camera_off/camera_on events.
  virtual std::string id() const = 0;
  // Seconds between frames (rounded by the simulator to whole physics steps, >= 1).
  virtual double period_s() const = 0;
  // Seconds from capture to arrival (rounded to whole physics steps): the
  // frame enters the stream that much later, stamped with its capture time.
  virtual double latency_s() const { return 0.0; }
  // The frame for this scene, stamped scene.stamp; nothing when the sensor
  // has no frame to give (dropped frame). Not called while the camera is off.
  virtual std::optional<world::CameraFrame> capture(const SceneState& scene) = 0;
};

// A camera that reports detections directly, with no frame (the analytic
// fast path, `detector: analytic`): switched and scheduled like a FrameSensor.
class DetectionSensor {
 public:
  virtual ~DetectionSensor() = default;
  virtual std::string id() const = 0;
  virtual double period_s() const = 0;
  virtual double latency_s() const { return 0.0; }  // as FrameSensor's
  // The marker pixel for this scene, stamped scene.stamp; nothing when the robot is not seen.
  virtual std::optional<world::MarkerObservation> detect(const SceneState& scene) = 0;
};

}  // namespace sim
