#pragma once
// From a marker seen in the image to where the robot is on the floor: the
// marker centre back-projected onto the marker's plane, with a covariance
// from the detector's pixel noise propagated to first order,
//   covariance = sigma^2 J J^T,   J = d(x, y) / d(u, v)
// (J by central differences of back_project_to_plane, 0.5 px steps), so
// detections far away or at a grazing angle are trusted less.

#include <optional>
#include <string>

#include "cameras/camera_model.h"
#include "cameras/marker_detector.h"
#include "world/measurements.h"

namespace cameras {

// d(x, y) / d(u, v) of the plane point seen at `pixel` (metres per pixel),
// or nothing when the pixel (or a neighbour 0.5 px away) misses the plane.
std::optional<Eigen::Matrix2d> back_projection_jacobian(const PinholeCamera& camera, const Eigen::Vector2d& pixel,
                                                        double plane_height);

// A world::Detection at the back-projected marker centre; pixel_noise_stddev
// is the detector's centre error (pixels, 1 sigma per axis); marker_height
// in metres (RobotAppearance::marker_height). Nothing when the ray misses
// the plane.
std::optional<world::Detection> to_floor_detection(const PinholeCamera& camera, const MarkerDetection& detection,
                                                   double marker_height, double pixel_noise_stddev, double stamp,
                                                   const std::string& camera_id);

}  // namespace cameras
