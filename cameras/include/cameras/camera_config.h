#pragma once
// Fixed environmental cameras of a scenario (its `cameras:` list): the
// parameter struct and its strict YAML loader, with everything else about a
// camera in cameras/ (DESIGN.md); the simulator renders through it. Every
// key, unit and default: docs/scenario-keys.md ("cameras").

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cameras/camera_model.h"
#include "world/geometry.h"
#include "world/pose2.h"
#include "world/yaml_reader.h"

namespace cameras {

struct CameraConfig {
  enum class Detector {
    kRendered,  // OSMesa frame -> marker detector, from pixels only (the default)
    kAnalytic,  // the true marker centre projected + Gaussian pixel noise (fast, for sweeps)
  };
  std::string id;  // unique, [A-Za-z0-9_-]+ (names frame files; camera_off/on events refer to it)
  cameras::CameraIntrinsics intrinsics;
  cameras::CameraPose pose;
  double rate_hz = 10.0;  // frames (or analytic detections) per second
  double latency_s = 0.0;  // from capture to arrival in the stream; the frame keeps its capture stamp
  Detector detector = Detector::kRendered;
  // Marker centre error, pixels (1 sigma per image axis): analytic adds this
  // much noise; both paths use it for the detection's covariance.
  double pixel_noise_px = 0.3;
  // analytic: the share of detections dropped at random (people in the way,
  // motion blur), to ask how reliable a camera must be to help.
  double miss_rate = 0.0;
  double image_noise = 0.0;  // rendered: Gaussian noise per pixel and channel, 8-bit levels (0: clean)
  bool enabled = true;       // false: off from the start, until a camera_on event
  // What turns its pixels into floor points: empty for the simulator's true
  // camera (`calibration: truth`), else a calibration file's path (resolved
  // against the scenario's folder) that names this camera.
  std::string calibration_file;
  bool calibration_online = false;  // `calibration: online`: the run calibrates it from a localizer's estimate

  // A camera on a robot of the team (its `robots:` entry's `cameras:`): the
  // robot's index, and `pose` is then in the robot's frame (x forward, y
  // left, z up from the floor under its centre). It moves with the robot,
  // looks for the other robots' markers, and back-projects through its
  // known mount and intrinsics (no calibration).
  std::optional<std::size_t> mounted_on;
  cameras::PinholeCamera camera() const { return {intrinsics, pose}; }
};

// Where a mounted camera is when its robot is at `robot` (world frame).
CameraPose mounted_pose(const CameraPose& in_robot_frame, const world::Pose2& robot);

// The `cameras:` list (an empty list is allowed). Checks every key strictly,
// ids unique, rates no faster than `physics_hz`, and that each camera sees
// some floor of `world` (a camera that sees none is an error naming it).
std::vector<CameraConfig> parse_camera_configs(const world::YamlNode& list, const world::WorldGeometry& world,
                                               double physics_hz);

// A robot's `cameras:` list (robot `robot` of the team): the fixed cameras'
// keys but calibration (a mounted camera's mount and intrinsics are known),
// analytic detection and miss_rate; position and orientation in the robot's
// frame. Each must see the floor ahead of the robot within 20 m.
std::vector<CameraConfig> parse_mounted_camera_configs(const world::YamlNode& list, std::size_t robot,
                                                       double physics_hz);

// camera_off / camera_on events in the scenario's `events:` list must name a
// camera of `cameras` (the simulator cannot check this: it only knows the
// sensors added to it). Throws world::InputError at the event's `camera` key.
void check_camera_events(const world::YamlNode& scenario_root, const std::vector<CameraConfig>& cameras);

}  // namespace cameras
