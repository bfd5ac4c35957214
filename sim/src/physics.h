#pragma once
// Box2D 2.4 behind a small class (private to sim/: Box2D never leaves this
// folder). One static body holds every wall, box and polygon piece; the
// robot is a dynamic disc driven by setting its velocity each step (lateral
// friction: it never slides sideways by itself), one per robot of a team,
// each an obstacle to the others' lasers; moving obstacles are
// kinematic bodies. Top-down world: no gravity. Ray casts find the walls
// through a grid of their own (static_ray_index.h), not Box2D's tree.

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

class StaticRayIndex;

class Physics {
 public:
  // A team: robot k is `robots[k]` (at least one).
  Physics(const world::WorldGeometry& world, const std::vector<RobotConfig>& robots,
          const std::vector<ObstacleConfig>& obstacles, double step_s);
  Physics(const world::WorldGeometry& world, const RobotConfig& robot, const std::vector<ObstacleConfig>& obstacles,
          double step_s)
      : Physics(world, std::vector<RobotConfig>{robot}, obstacles, step_s) {}
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  // Robot velocity for the next step: forward along its heading (m/s) and
  // turn rate (rad/s); contacts may still stop or push it.
  void set_robot_velocity(double forward, double angular, std::size_t robot = 0);
  void set_obstacle_velocity(std::size_t index, const Eigen::Vector2d& velocity);  // m/s, world frame
  void step();

  world::Pose2 robot_pose(std::size_t robot = 0) const;
  void teleport_robot(const world::Pose2& pose, std::size_t robot = 0);
  std::size_t robot_count() const { return robots_.size(); }
  Eigen::Vector2d obstacle_position(std::size_t index) const;

  // Metres from `origin` along the unit vector `direction` (world frame) to
  // the first surface other than robot `from`'s own (the other robots' discs
  // are surfaces), or nothing within max_range.
  // Bit for bit what cast_ray_reference returns, except possibly when two
  // surfaces are hit at the same point to within float rounding (where an
  // obstacle's outline crosses a wall's face, or a corner where pieces meet):
  // then the two may return different ones of the two hits, an ulp or so of
  // the float fraction apart (under 1e-6 m at 8 m), as the tree's answer
  // there depends on the order it visits them in.
  std::optional<double> cast_ray(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                 double max_range, std::size_t from = 0) const;
  // The same query through Box2D's dynamic tree (b2World::RayCast with a
  // closest-hit callback that filters out robot `from`): the oracle for
  // cast_ray in tests and its baseline in benchmarks. Not counted in rays_cast.
  std::optional<double> cast_ray_reference(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                                           double max_range, std::size_t from = 0) const;
  std::uint64_t rays_cast() const { return rays_cast_; }
  std::size_t static_piece_count() const { return static_pieces_; }

 private:
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> robots_;
  std::vector<double> robot_reach_;  // each robot's disc radius
  std::vector<b2Body*> obstacles_;
  std::vector<double> obstacle_reach_;  // metres from each obstacle's centre to its farthest point
  std::unique_ptr<StaticRayIndex> walls_index_;
  float step_s_;
  std::size_t static_pieces_ = 0;
  mutable std::uint64_t rays_cast_ = 0;
};

}  // namespace sim
