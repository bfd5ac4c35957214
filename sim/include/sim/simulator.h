#pragma once
// The Box2D simulator as a MeasurementSource: a team of differential-drive
// robots (one, or a scenario's `robots:`) in the world geometry with moving
// obstacles, each driven by its controller and sensed by its wheel odometry
// and laser (which the other robots' bodies block), plus any frame sensors
// (virtual cameras), with scheduled events. Fixed physics step; simulated
// time runs as fast as the machine allows.
//
// Stream (stamps never decrease, except a late camera's; all stamps are whole physics steps
// k / physics_hz, from 0 to duration): at each stamp, in this order,
//   Event         (kidnap, camera_off/on, obstacle_start/stop, due at this step)
// then for each robot of the team in turn (its readings carry its index):
//   OdometryReading  every round(physics_hz / odometry.rate) steps
//   GroundTruth   once, when anything below or above is emitted at this stamp
//   LaserScan     every round(physics_hz / laser.rate) steps (if enabled)
// then the cameras:
//   CameraFrame   from each frame sensor that is on, every round(period * physics_hz) steps
//   MarkerObservation  from each analytic (detection) sensor that is on and sees the robot, likewise
//   (a camera with latency: its frames and detections captured at earlier
//   steps that arrive at this one, after the above, with their capture stamps)
// A measurement describes the state after the step that ended at its stamp
// (and after that stamp's events).

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "sim/config.h"
#include "sim/controllers.h"
#include "sim/frame_sensor.h"
#include "sim/obstacle_path.h"
#include "sim/source.h"

namespace sim {

class Physics;
class SimulatedRobot;

class Simulator : public MeasurementSource {
 public:
  // `config` as parse_simulator_config makes it (validated). Noise engines:
  // derive_seed(seed, "laser") and derive_seed(seed, "odometry"); a frame
  // sensor should seed its own from derive_seed(seed, "camera:" + id).
  explicit Simulator(SimulatorConfig config);
  ~Simulator() override;

  // Frames from this sensor enter the stream at its own period from the next
  // step on; camera_off / camera_on events with its id switch it. With
  // `on` false it starts switched off (until a camera_on event).
  void add_frame_sensor(std::unique_ptr<FrameSensor> sensor, bool on = true);
  // The same for a sensor that emits detections instead of frames.
  void add_detection_sensor(std::unique_ptr<DetectionSensor> sensor, bool on = true);
  // Drives robot `robot` with `controller` instead of the one its config
  // describes (e.g. a CalibrationDrive). Only before the first next(); the
  // caller may keep a raw pointer to it for as long as the simulator lives.
  void set_controller(std::unique_ptr<Controller> controller, std::size_t robot = 0);
  // Switches a frame or detection sensor from outside the scenario's events
  // (a calibration drive stops rendering a camera it has finished with);
  // takes effect from the next step. No event is emitted.
  void set_camera_on(const std::string& id, bool on);

  std::optional<world::Measurement> next() override;
  std::string description() const override;

  // The state at the current step: the stamp of the last measurement handed
  // out (the simulator steps on only when next() needs the next stamp).
  // World frame.
  const world::Pose2& true_pose(std::size_t robot = 0) const;
  // What odometry would report now (odometry frame; see odometry_noise.h).
  const world::Pose2& odometry_pose(std::size_t robot = 0) const;
  std::size_t robot_count() const { return robots_.size(); }
  SceneState scene() const;
  double time() const { return static_cast<double>(step_) / config_.physics_hz; }  // seconds, simulated
  const SimulatorConfig& config() const { return config_; }
  std::uint64_t rays_cast() const;
  const Controller& controller(std::size_t robot = 0) const;

 private:
  struct FrameSource {
    std::unique_ptr<FrameSensor> sensor;
    long period_steps = 1;
    long latency_steps = 0;
  };
  struct DetectionSource {
    std::unique_ptr<DetectionSensor> sensor;
    long period_steps = 1;
    long latency_steps = 0;
  };
  // A late camera's measurement and the step it arrives at.
  struct Delayed {
    long due_step;
    world::Measurement measurement;
  };

  void emit_step();     // the measurements at the current step
  // Into the stream now, or after `latency_steps` steps (a late camera).
  void deliver(world::Measurement m, long latency_steps);
  void advance_step();  // one physics step forward
  void apply_event(const EventConfig& event);
  long steps_for_period(double period_s) const;

  SimulatorConfig config_;
  double step_s_;
  long step_ = 0;
  long last_step_;
  bool step_emitted_ = false;  // the current step's measurements are queued
  std::unique_ptr<Physics> physics_;
  std::vector<std::unique_ptr<SimulatedRobot>> robots_;
  std::vector<ObstaclePath> obstacle_paths_;
  std::vector<double> obstacle_walked_;  // metres along each path
  std::vector<bool> obstacle_moving_;
  std::vector<FrameSource> frame_sources_;
  std::vector<DetectionSource> detection_sources_;
  std::set<std::string> cameras_off_;
  std::size_t next_event_ = 0;
  std::deque<world::Measurement> pending_;
  std::deque<Delayed> delayed_;  // by due step, then capture order
};

}  // namespace sim
