#include "cameras/camera_model.h"

#include <cassert>
#include <cmath>

namespace cameras {

CameraIntrinsics CameraIntrinsics::from_hfov(int width, int height, double hfov_rad) {
  assert(width > 0 && height > 0 && hfov_rad > 0.0 && hfov_rad < M_PI);
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  // The image spans width pixels edge to edge: half of it is width / 2.
  k.fx = k.fy = 0.5 * width / std::tan(0.5 * hfov_rad);
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

bool CameraIntrinsics::operator==(const CameraIntrinsics& o) const {
  return width == o.width && height == o.height && fx == o.fx && fy == o.fy && cx == o.cx && cy == o.cy &&
         k1 == o.k1 && k2 == o.k2;
}

namespace {

Eigen::Matrix3d from_axes(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z) {
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

}  // namespace

CameraPose CameraPose::look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  // Looking straight up or down: choose the image's up as world +y.
  if (x.norm() < 1e-9) x = z.cross(Eigen::Vector3d::UnitY());
  x.normalize();
  CameraPose pose;
  pose.position = position;
  pose.world_from_camera = from_axes(x, z.cross(x), z);
  return pose;
}

CameraPose CameraPose::from_yaw_pitch_roll(const Eigen::Vector3d& position, double yaw, double pitch_down,
                                           double roll) {
  const Eigen::Vector3d z(std::cos(pitch_down) * std::cos(yaw), std::cos(pitch_down) * std::sin(yaw),
                          -std::sin(pitch_down));
  const Eigen::Vector3d x0(std::sin(yaw), -std::cos(yaw), 0.0);  // horizontal, to the right of the axis
  const Eigen::Vector3d y0 = z.cross(x0);
  CameraPose pose;
  pose.position = position;
  pose.world_from_camera =
      from_axes(std::cos(roll) * x0 + std::sin(roll) * y0, -std::sin(roll) * x0 + std::cos(roll) * y0, z);
  return pose;
}

Eigen::Vector3d CameraPose::to_camera(const Eigen::Vector3d& world_point) const {
  return world_from_camera.transpose() * (world_point - position);
}

Eigen::Vector3d CameraPose::to_world(const Eigen::Vector3d& camera_point) const {
  return world_from_camera * camera_point + position;
}

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics, const CameraPose& pose)
    : intrinsics_(intrinsics), pose_(pose), max_undistorted_radius_(1e6) {
  assert(intrinsics.width > 0 && intrinsics.height > 0 && intrinsics.fx > 0.0 && intrinsics.fy > 0.0);
  // d/dr [r (1 + k1 r^2 + k2 r^4)] = 1 + 3 k1 r^2 + 5 k2 r^4: its first positive
  // root in r^2 (if any) is where the image of a wider angle starts to fold back.
  const double a = 5.0 * intrinsics.k2, b = 3.0 * intrinsics.k1;
  double root = -1.0;
  if (a == 0.0) {
    if (b < 0.0) root = -1.0 / b;
  } else {
    const double disc = b * b - 4.0 * a;
    if (disc >= 0.0) {
      const double s = std::sqrt(disc);
      for (double r2 : {(-b - s) / (2.0 * a), (-b + s) / (2.0 * a)})
        if (r2 > 0.0 && (root < 0.0 || r2 < root)) root = r2;
    }
  }
  if (root > 0.0) max_undistorted_radius_ = std::sqrt(root);
}

Eigen::Vector2d PinholeCamera::distort(const Eigen::Vector2d& p) const {
  const double r2 = p.squaredNorm();
  return p * (1.0 + r2 * (intrinsics_.k1 + r2 * intrinsics_.k2));
}

Eigen::Vector2d PinholeCamera::undistort(const Eigen::Vector2d& d) const {
  if (!intrinsics_.has_distortion()) return d;
  Eigen::Vector2d p = d;
  for (int i = 0; i < 50; ++i) {
    const double r2 = p.squaredNorm();
    const Eigen::Vector2d next = d / (1.0 + r2 * (intrinsics_.k1 + r2 * intrinsics_.k2));
    const bool done = (next - p).squaredNorm() < 1e-24;
    p = next;
    if (done) break;
  }
  return p;
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& world_point) const {
  const Eigen::Vector3d c = pose_.to_camera(world_point);
  if (c.z() <= 1e-3) return std::nullopt;
  const Eigen::Vector2d n(c.x() / c.z(), c.y() / c.z());
  if (n.norm() >= max_undistorted_radius_) return std::nullopt;
  const Eigen::Vector2d d = distort(n);
  return Eigen::Vector2d(intrinsics_.fx * d.x() + intrinsics_.cx, intrinsics_.fy * d.y() + intrinsics_.cy);
}

Eigen::Vector3d PinholeCamera::pixel_ray(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d d((pixel.x() - intrinsics_.cx) / intrinsics_.fx, (pixel.y() - intrinsics_.cy) / intrinsics_.fy);
  const Eigen::Vector2d n = undistort(d);
  return (pose_.world_from_camera * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
}

std::optional<Eigen::Vector3d> PinholeCamera::back_project_to_plane(const Eigen::Vector2d& pixel,
                                                                    double plane_height) const {
  const Eigen::Vector3d ray = pixel_ray(pixel);
  if (std::abs(ray.z()) < 1e-12) return std::nullopt;
  const double s = (plane_height - pose_.position.z()) / ray.z();
  if (s <= 0.0) return std::nullopt;
  Eigen::Vector3d p = pose_.position + s * ray;
  p.z() = plane_height;  // exactly on the plane, not one rounding away
  return p;
}

bool PinholeCamera::in_image(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < intrinsics_.width - 0.5 &&
         pixel.y() < intrinsics_.height - 0.5;
}

bool PinholeCamera::in_view(const Eigen::Vector3d& world_point) const {
  const auto px = project(world_point);
  return px && in_image(*px);
}

}  // namespace cameras
