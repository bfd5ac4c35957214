#pragma once
// What moves in front of the cameras: the robot (a grey cylinder wearing a
// two-coloured marker on top) and moving obstacles. The static world is
// given to the renderer once; a DynamicScene is all that changes per frame.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "world/geometry.h"
#include "world/pose2.h"
#include "world/robot_description.h"

namespace cameras {

// The robot and its marker: world's one description (world/robot_description.h).
using MarkerStyle = world::MarkerStyle;
using RobotAppearance = world::RobotDescription;

struct MovingObstacle {
  enum class Shape { cylinder, box };
  Shape shape = Shape::cylinder;
  world::Pose2 pose;       // centre and yaw on the floor
  double radius = 0.25;    // metres (cylinder)
  Eigen::Vector2d size{0.5, 0.5};  // metres along its own x, y (box)
  double height = 1.7;     // metres
  world::Color color{70, 90, 160};
};

struct DynamicScene {
  // The robot whose marker the masks label (nothing: none in the frame), and
  // its appearance: 0 RendererParams::robot, k >= 1 RendererParams::teammates[k - 1].
  std::optional<world::Pose2> robot;
  std::size_t robot_appearance = 0;
  // A team's other robots: drawn in colour frames and hiding what is behind
  // them in masks, never labelled.
  struct OtherRobot {
    world::Pose2 pose;
    std::size_t appearance = 0;
  };
  std::vector<OtherRobot> others;
  std::vector<MovingObstacle> obstacles;
};

// The marker's centre in the world (metres), for a robot at `pose`.
inline Eigen::Vector3d marker_centre(const RobotAppearance& robot, const world::Pose2& pose) {
  return {pose.x, pose.y, robot.marker_height()};
}

// Points along the marker's outline in the world (for its projected area).
std::vector<Eigen::Vector3d> marker_outline(const RobotAppearance& robot, const world::Pose2& pose,
                                            int points = 48);

}  // namespace cameras
