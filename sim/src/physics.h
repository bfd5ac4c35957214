#pragma once
// Box2D 2.4 behind a small class (private to sim/: Box2D never leaves this
// folder). One static body holds every wall, box and polygon piece; the
// robot is a dynamic disc driven by setting its velocity each step (lateral
// friction: it never slides sideways by itself); moving obstacles are
// kinematic bodies. Top-down world: no gravity.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sim/config.h"
#include "world/pose2.h"

class b2World;
class b2Body;

namespace sim {

class Physics {
 public:
  Physics(const world::WorldGeometry& world, const RobotConfig& robot, const std::vector<ObstacleConfig>& obstacles,
          double step_s);
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Robot velocity for the next step: forward along its heading (m/s) and
  // turn rate (rad/s); contacts may still stop or push it.
  void set_robot_velocity(double forward, double angular);
  void set_obstacle_velocity(std::size_t index, const Eigen::Vector2d& velocity);  // m/s, world frame
  void step();

  world::Pose2 robot_pose() const;
  void teleport_robot(const world::Pose2& pose);
  Eigen::Vector2d obstacle_position(std::size_t index) const;

  // Metres from `origin` along the unit vector `direction` (world frame) to
  // the first surface other than the robot's own, or nothing within max_range.
  std::optional<double> cast_ray(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                 double max_range) const;
  std::uint64_t rays_cast() const { return rays_cast_; }
  std::size_t static_piece_count() const { return static_pieces_; }

 private:
  std::unique_ptr<b2World> world_;
  b2Body* robot_ = nullptr;
  std::vector<b2Body*> obstacles_;
  float step_s_;
  std::size_t static_pieces_ = 0;
  mutable std::uint64_t rays_cast_ = 0;
};

}  // namespace sim
