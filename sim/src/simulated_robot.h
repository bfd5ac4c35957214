#pragma once
// One robot of the simulator's team (private to sim/): its controller, wheel
// speeds, true and odometry poses, and the noise engines of its odometry and
// laser. The Simulator owns the physics and the stream; this owns what is
// the robot's own, so a team is a list of these.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "sim/config.h"
#include "sim/controllers.h"
#include "sim/laser_noise.h"
#include "sim/odometry_faults.h"
#include "sim/odometry_noise.h"
#include "world/measurements.h"
#include "world/random.h"

namespace sim {

class Physics;

class SimulatedRobot {
 public:
  // Robot `index` of the team. Its engines: derive_seed(seed, "laser"),
  // "odometry" and "odometry_faults" for the first robot (a lone robot's
  // stream is as it always was), with ":" + id appended for the others.
  SimulatedRobot(const RobotSetup& setup, std::size_t index, std::uint64_t seed, double duration_s,
                 double physics_hz, const Physics& physics);

  const RobotSetup& setup() const { return setup_; }
  std::size_t index() const { return index_; }
  const world::Pose2& true_pose() const { return true_pose_; }
  const world::Pose2& odometry_pose() const { return odometry_pose_; }
  const Controller& controller() const { return *controller_; }
  void set_controller(std::unique_ptr<Controller> controller) { controller_ = std::move(controller); }

  bool odometry_due(long step) const { return step % odometry_period_steps_ == 0; }
  bool laser_due(long step) const { return setup_.laser.enabled && step % laser_period_steps_ == 0; }

  // Before a physics step: the controller's wheel speeds at `time` within the
  // limits, as a velocity for the body.
  void drive(double time, double step_s, Physics& physics);
  // After it: the body's new pose; the encoders turn as commanded.
  void moved(const Physics& physics, double step_s);
  // A kidnap: put where `pose` says, unseen by odometry.
  void teleported(const Physics& physics);

  // The odometry reading due at `stamp` (nothing while a fault drops it).
  std::optional<world::OdometryReading> odometry_reading(double stamp);
  world::LaserScan scan(double stamp, const Physics& physics);

 private:
  RobotSetup setup_;
  std::size_t index_;
  long odometry_period_steps_, laser_period_steps_;
  std::unique_ptr<Controller> controller_;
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
  std::vector<Eigen::Vector2d> beam_directions_;  // unit vectors in the laser frame
};

}  // namespace sim
