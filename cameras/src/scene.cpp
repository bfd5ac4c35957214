#include "cameras/scene.h"

#include <algorithm>
#include <cmath>

namespace cameras {

std::vector<Eigen::Vector3d> marker_outline(const RobotAppearance& robot, const world::Pose2& pose, int points) {
  std::vector<Eigen::Vector3d> outline;
  const double r = robot.marker.radius, z = robot.marker_height();
  for (int i = 0; i < points; ++i) {
    const double a = 2.0 * M_PI * i / points;
    Eigen::Vector2d local(std::cos(a), std::sin(a));
    // A square's outline: the circle's direction pushed out to the square's edge.
    if (robot.marker.shape == MarkerStyle::Shape::square) local /= std::max(std::abs(local.x()), std::abs(local.y()));
    const Eigen::Vector2d w = pose.transform_point(r * local);
    outline.emplace_back(w.x(), w.y(), z);
  }
  return outline;
}

}  // namespace cameras
