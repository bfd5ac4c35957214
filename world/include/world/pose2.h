#pragma once
// SE(2) pose: the robot's (x, y, theta) in the world frame (x right, y up,
// theta counter-clockwise from +x; metres and radians). DESIGN.md "Frames".

#include <Eigen/Core>
#include <cmath>

namespace world {

// Wraps an angle to [-pi, pi). Inline: the filter calls it per particle.
inline double normalize_angle(double radians) {
  // fmod keeps precision for large inputs; the second fold maps +pi to -pi.
  // Below two turns fmod is a subtraction of 0 or 2 pi, exact either way
  // (Sterbenz): done so, the same bits for a fraction of fmod's cost.
  constexpr double kTurn = 2.0 * M_PI;
  double a = radians + M_PI;
  if (a >= kTurn && a < 2.0 * kTurn)
    a -= kTurn;
  else if (!(a > -kTurn && a < kTurn))  // also NaN and the infinities
    a = std::fmod(a, kTurn);
  if (a < 0.0) a += 2.0 * M_PI;
  a -= M_PI;
  return a >= M_PI ? a - 2.0 * M_PI : a;
}

// Smallest signed difference a - b, in [-pi, pi).
inline double angle_difference(double a, double b) { return normalize_angle(a - b); }

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // radians, kept in [-pi, pi) by every operation below

  Pose2() = default;
  Pose2(double x_m, double y_m, double theta_rad);

  Eigen::Vector2d translation() const { return {x, y}; }

  // this ⊕ other: `other` expressed in this pose's frame, taken to the world.
  Pose2 compose(const Pose2& other) const;
  Pose2 operator*(const Pose2& other) const { return compose(other); }
  Pose2 inverse() const;
  // The motion from this pose to `to`, in this pose's frame: inverse() * to.
  Pose2 between(const Pose2& to) const { return inverse().compose(to); }

  // A point given in this pose's frame, expressed in the world frame.
  Eigen::Vector2d transform_point(const Eigen::Vector2d& local) const;
  // A world point, expressed in this pose's frame.
  Eigen::Vector2d inverse_transform_point(const Eigen::Vector2d& world_point) const;
};

}  // namespace world
