#pragma once
// The Box2D simulator as a MeasurementSource: a differential-drive robot in
// the world geometry with moving obstacles, driven by a controller, sensed by
// wheel odometry, a laser and any frame sensors (virtual cameras), with
// scheduled events. Fixed physics step; simulated time runs as fast as the
// machine allows.
//
// Stream (stamps never decrease, except a late camera's; all stamps are whole physics steps
// k / physics_hz, from 0 to duration): at each stamp, in this order,
//   Event         (kidnap, camera_off/on, obstacle_start/stop, due at this step)
//   OdometryReading  every round(physics_hz / odometry.rate) steps
//   GroundTruth   once, when anything below or above is emitted at this stamp
//   LaserScan     every round(physics_hz / laser.rate) steps (if enabled)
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
#include "sim/laser_noise.h"
#include "sim/obstacle_path.h"
#include "sim/odometry_noise.h"
#include "sim/source.h"

namespace sim {

class Physics;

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
  // Drives the robot with `controller` instead of the one config().controller
  // describes (e.g. a CalibrationDrive). Only before the first next(); the
  // caller may keep a raw pointer to it for as long as the simulator lives.
  void set_controller(std::unique_ptr<Controller> controller);
  // Switches a frame or detection sensor from outside the scenario's events
  // (a calibration drive stops rendering a camera it has finished with);
  // takes effect from the next step. No event is emitted.
  void set_camera_on(const std::string& id, bool on);

  std::optional<world::Measurement> next() override;
  std::string description() const override;

  // The state at the current step: the stamp of the last measurement handed
  // out (the simulator steps on only when next() needs the next stamp).
  // World frame.
  const world::Pose2& true_pose() const { return true_pose_; }
  // What odometry would report now (odometry frame; see odometry_noise.h).
  const world::Pose2& odometry_pose() const { return odometry_pose_; }
  SceneState scene() const;
  double time() const { return static_cast<double>(step_) / config_.physics_hz; }  // seconds, simulated
  const SimulatorConfig& config() const { return config_; }
  std::uint64_t rays_cast() const;
  const Controller& controller() const { return *controller_; }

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
  void update_odometry_reading();
  world::LaserScan scan();
  long steps_for_period(double period_s) const;

  SimulatorConfig config_;
  double step_s_;
  long step_ = 0;
  long last_step_;
  bool step_emitted_ = false;  // the current step's measurements are queued
  long odometry_period_steps_;
  long laser_period_steps_;
  std::unique_ptr<Physics> physics_;
  std::unique_ptr<Controller> controller_;
  std::vector<ObstaclePath> obstacle_paths_;
  std::vector<double> obstacle_walked_;  // metres along each path
  std::vector<bool> obstacle_moving_;
  std::vector<FrameSource> frame_sources_;
  std::vector<DetectionSource> detection_sources_;
  std::set<std::string> cameras_off_;
  std::size_t next_event_ = 0;
  std::deque<world::Measurement> pending_;
  std::deque<Delayed> delayed_;  // by due step, then capture order
  std::vector<Eigen::Vector2d> beam_directions_;  // unit vectors in the laser frame

  WheelSpeeds wheels_;  // actual rim speeds, m/s (after the acceleration limit)
  world::Pose2 true_pose_;
  world::Pose2 motion_since_reading_;  // true body motion since the last odometry reading (no kidnaps)
  world::Pose2 odometry_pose_;
  EncoderOdometry encoders_;
  ThrunOdometryNoise thrun_;
  LaserNoiseModel laser_noise_;
  std::mt19937_64 odometry_rng_;
  OdometryFaultInjector odometry_faults_;
  world::Mt19937_64 laser_rng_;
};

}  // namespace sim
