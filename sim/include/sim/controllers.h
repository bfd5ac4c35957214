#pragma once
// Controllers: what the experimenter makes the robot do. They steer by the
// true pose (the script of the experiment, not the robot's own navigation),
// so a run drives the same path whatever a localizer believes.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sim/config.h"
#include "world/pose2.h"

namespace sim {

// Commanded rim speeds of the two wheels, m/s (positive: forward).
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // The command for the physics step starting at time_s (seconds) with the
  // robot at `pose` (world frame).
  virtual WheelSpeeds command(double time_s, const world::Pose2& pose) = 0;
  // True once the controller has nothing more to do (it then commands 0).
  virtual bool done() const = 0;
};

// Drives to each waypoint in turn: turns on the spot while the target is more
// than 90 degrees off the heading, otherwise drives at speed * cos(error)
// while turning at heading_gain * error; brakes for the last waypoint so it
// stops there (v <= sqrt(max_wheel_acceleration * distance)).
class WaypointController : public Controller {
 public:
  WaypointController(std::vector<Eigen::Vector2d> waypoints, const ControllerConfig& config,
                     const RobotConfig& robot);
  WheelSpeeds command(double time_s, const world::Pose2& pose) override;
  bool done() const override { return done_; }
  std::size_t current_waypoint() const { return index_; }
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }

 private:
  std::vector<Eigen::Vector2d> waypoints_;
  ControllerConfig config_;
  RobotConfig robot_;
  std::size_t index_ = 0;
  bool done_ = false;
};

// The waypoints of a boustrophedon (zig-zag) sweep through `polygon`: evenly
// spaced lines along `direction` (radians), no further apart than `spacing`
// (metres), the first and last `margin` inside the polygon's extent across
// the lines; each line runs between its outermost crossings with the
// polygon's edges, shortened by `margin` at both ends; alternate lines run
// back. Meant for convex polygons (a camera's view of the floor).
std::vector<Eigen::Vector2d> zigzag_waypoints(const std::vector<Eigen::Vector2d>& polygon, double spacing,
                                              double margin, double direction);

// Holds each segment's wheel speeds for its duration, then stops.
class ScriptedController : public Controller {
 public:
  explicit ScriptedController(std::vector<WheelSpeedSegment> segments) : segments_(std::move(segments)) {}
  WheelSpeeds command(double time_s, const world::Pose2& pose) override;
  bool done() const override { return done_; }

 private:
  std::vector<WheelSpeedSegment> segments_;
  bool done_ = false;
};

// Runs its steps one after the other: each until it is done(), then the
// next; scripted steps count time from their own start.
class SequenceController : public Controller {
 public:
  SequenceController(const std::vector<ControllerConfig>& steps, const RobotConfig& robot);
  WheelSpeeds command(double time_s, const world::Pose2& pose) override;
  bool done() const override { return current_ >= steps_.size(); }
  std::size_t current_step() const { return current_; }

 private:
  std::vector<std::unique_ptr<Controller>> steps_;
  std::size_t current_ = 0;
  double step_start_s_ = 0.0;  // when the current step began, seconds
};

// Stands still.
class IdleController : public Controller {
 public:
  WheelSpeeds command(double, const world::Pose2&) override { return {}; }
  bool done() const override { return true; }
};

std::unique_ptr<Controller> make_controller(const ControllerConfig& config, const RobotConfig& robot);

}  // namespace sim
