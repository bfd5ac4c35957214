#pragma once
// What moves in front of the cameras: the robot (a grey cylinder wearing a
// two-coloured marker on top) and moving obstacles. The static world is
// given to the renderer once; a DynamicScene is all that changes per frame.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "world/geometry.h"
#include "world/pose2.h"

namespace cameras {

// The marker the detector looks for: a flat shape split through its centre
// into two saturated colours (the colour transition the detector checks).
// The split line is the robot's lateral axis: `front_color` faces the
// robot's heading, `back_color` the other way.
struct MarkerStyle {
  enum class Shape { disc, square };
  Shape shape = Shape::disc;
  double radius = 0.12;  // metres: the disc's radius, or half the square's side
  world::Color front_color{235, 20, 235};  // magenta
  world::Color back_color{20, 200, 40};    // green
};

struct RobotAppearance {
  double body_radius = 0.25;  // metres (the footprint radius)
  double body_height = 0.4;   // metres: the marker lies on top
  world::Color body_color{128, 128, 128};
  MarkerStyle marker;

  // Height of the marker's plane above the floor (metres): what the
  // detections are back-projected onto.
  double marker_height() const { return body_height + 0.005; }
};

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
  std::optional<world::Pose2> robot;  // nothing: no robot in the frame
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
