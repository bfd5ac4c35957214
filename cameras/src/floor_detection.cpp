#include "cameras/floor_detection.h"

namespace cameras {

std::optional<Eigen::Matrix2d> back_projection_jacobian(const PinholeCamera& camera, const Eigen::Vector2d& pixel,
                                                        double plane_height) {
  const double h = 0.5;  // pixels: small against the lens, large against rounding
  Eigen::Matrix2d j;
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector2d step = Eigen::Vector2d::Zero();
    step[axis] = h;
    const auto plus = camera.back_project_to_plane(pixel + step, plane_height);
    const auto minus = camera.back_project_to_plane(pixel - step, plane_height);
    if (!plus || !minus) return std::nullopt;
    j.col(axis) = (plus->head<2>() - minus->head<2>()) / (2.0 * h);
  }
  return j;
}

std::optional<world::Detection> to_floor_detection(const PinholeCamera& camera, const MarkerDetection& detection,
                                                   double marker_height, double pixel_noise_stddev, double stamp,
                                                   const std::string& camera_id) {
  const auto point = camera.back_project_to_plane(detection.centre, marker_height);
  const auto j = back_projection_jacobian(camera, detection.centre, marker_height);
  if (!point || !j) return std::nullopt;
  world::Detection d;
  d.stamp = stamp;
  d.camera_id = camera_id;
  d.position = point->head<2>();
  d.covariance = pixel_noise_stddev * pixel_noise_stddev * (*j) * j->transpose();
  d.pixel = detection.centre;
  return d;
}

}  // namespace cameras
