#include "world/pose2.h"

#include <cmath>

namespace world {

Pose2::Pose2(double x_m, double y_m, double theta_rad)
    : x(x_m), y(y_m), theta(normalize_angle(theta_rad)) {}

Pose2 Pose2::compose(const Pose2& other) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, theta + other.theta};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-c * x - s * y, s * x - c * y, -theta};
}

Eigen::Vector2d Pose2::transform_point(const Eigen::Vector2d& local) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
}

Eigen::Vector2d Pose2::inverse_transform_point(const Eigen::Vector2d& p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double dx = p.x() - x, dy = p.y() - y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace world
