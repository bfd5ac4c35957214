#pragma once
// The robot as others see it: its footprint and the marker it wears, one
// description read by the simulator (collisions, rendering), the detector
// (training, the analytic model), calibration (the plane every pair lies
// on) and the log commands' defaults. A robot is a grey cylinder with a
// two-coloured marker lying on top.

#include "world/geometry.h"

namespace world {

// The marker the detector looks for: a flat shape split through its centre
// into two saturated colours (the colour transition the detector checks).
// The split line is the robot's lateral axis: `front_color` faces the
// robot's heading, `back_color` the other way.
struct MarkerStyle {
  enum class Shape { disc, square };
  Shape shape = Shape::disc;
  double radius = 0.12;  // metres: the disc's radius, or half the square's side
  Color front_color{235, 20, 235};  // magenta
  Color back_color{20, 200, 40};    // green
};

struct RobotDescription {
  double footprint_radius = 0.25;  // metres: the circle that collides, and the body's radius
  double body_height = 0.4;        // metres: the marker lies on top
  Color body_color{128, 128, 128};
  MarkerStyle marker;

  // How far the marker's plane lies above the body's top (metres).
  static constexpr double kMarkerLift = 0.005;

  // Height of the marker's plane above the floor (metres): what the
  // detections are back-projected onto (0.405 m by default).
  double marker_height() const { return body_height + kMarkerLift; }
};

// The default robot's marker height (metres): the default where no robot is
// at hand (a calibration file without the key, a log's calibration).
inline double default_marker_height() { return RobotDescription{}.marker_height(); }

}  // namespace world
