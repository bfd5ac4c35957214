#pragma once
// A fixed colour camera: pinhole intrinsics with radial distortion (k1, k2)
// and a pose in the world.
//
// Frames. World: x, y on the floor, z up (metres), as DESIGN.md "Frames" with
// height added. Camera: OpenCV's convention, x right, y down, z forward along
// the optical axis. Image: u right, v down, pixel centres at integer
// coordinates, so the image spans [-0.5, width - 0.5] x [-0.5, height - 0.5].

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "cameras/visibility.h"

namespace cameras {

struct CameraIntrinsics {
  int width = 640;   // pixels
  int height = 480;  // pixels
  double fx = 500.0, fy = 500.0;  // focal lengths, pixels
  double cx = 319.5, cy = 239.5;  // principal point, pixels
  // Radial distortion on normalized coordinates (Brown's model, as OpenCV):
  // x_distorted = x (1 + k1 r^2 + k2 r^4), r^2 = x^2 + y^2.
  double k1 = 0.0, k2 = 0.0;

  // Square pixels, principal point at the image centre, no distortion;
  // hfov_rad is the full horizontal field of view, in (0, pi).
  static CameraIntrinsics from_hfov(int width, int height, double hfov_rad);
  bool has_distortion() const { return k1 != 0.0 || k2 != 0.0; }
  bool operator==(const CameraIntrinsics& o) const;
};

// Where the camera is: its optical centre and orientation in the world.
struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();              // metres, world frame
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();  // columns: camera x, y, z axes in the world

  // Looking from `position` at `target`; the image's x axis stays horizontal
  // (no roll). Looking straight down, the image's up is world +y.
  static CameraPose look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target);
  // yaw: heading of the optical axis about world z, counter-clockwise from +x;
  // pitch_down: tilt of the axis below the horizon; roll: rotation about the
  // optical axis turning the camera's x axis toward its y axis. Radians.
  static CameraPose from_yaw_pitch_roll(const Eigen::Vector3d& position, double yaw, double pitch_down,
                                        double roll = 0.0);

  Eigen::Vector3d to_camera(const Eigen::Vector3d& world_point) const;
  Eigen::Vector3d to_world(const Eigen::Vector3d& camera_point) const;
};

class PinholeCamera {
 public:
  // Asserts a valid image size and positive focal lengths.
  PinholeCamera(const CameraIntrinsics& intrinsics, const CameraPose& pose);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const CameraPose& pose() const { return pose_; }

  // Normalized image coordinates (x/z, y/z) with and without lens distortion.
  Eigen::Vector2d distort(const Eigen::Vector2d& undistorted) const;
  // Inverse of distort by fixed-point iteration (converges for the moderate
  // distortion of real lenses, |k1| r^2 < ~0.3).
  Eigen::Vector2d undistort(const Eigen::Vector2d& distorted) const;

  // The pixel where a world point appears, or nothing when it is behind the
  // camera (depth <= 1 mm) or so far off-axis that the distortion polynomial
  // folds back. The pixel may lie outside the image: see in_view.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& world_point) const;
  // The world point on the horizontal plane z = plane_height seen at `pixel`,
  // or nothing when the pixel's ray does not reach the plane in front of the camera.
  std::optional<Eigen::Vector3d> back_project_to_plane(const Eigen::Vector2d& pixel, double plane_height) const;
  // Unit direction (world frame) of the ray through a pixel.
  Eigen::Vector3d pixel_ray(const Eigen::Vector2d& pixel) const;
  // In front of the camera and inside the image (ignores occlusion: see LineOfSight).
  bool in_view(const Eigen::Vector3d& world_point) const;
  bool in_image(const Eigen::Vector2d& pixel) const;
  // The floor region this camera sees in `world`, clipped by the image bounds
  // and by walls and furniture (see visible_floor_region in visibility.h).
  FloorRegion visible_floor_polygon(const world::WorldGeometry& world, const VisibleFloorParams& params = {}) const {
    return visible_floor_region(*this, world, params);
  }

 private:
  CameraIntrinsics intrinsics_;
  CameraPose pose_;
  // Largest undistorted radius at which distort() is still increasing.
  double max_undistorted_radius_;
};

}  // namespace cameras
