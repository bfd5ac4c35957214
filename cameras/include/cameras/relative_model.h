#pragma once
// What a robot-mounted camera's marker pixel says of the robot it saw: the
// marker's centre on its plane in the detector's frame (x forward, y left),
// with a covariance learned, as the fixed cameras' model is, by maximum
// likelihood from pairs the simulator can label: frames rendered with the
// other robot at random places in view, its marker found by the detector
// (pixels only), back-projected through the known mount, against the true
// relative position. In polar terms the error is Gaussian with
//   sigma_range(r) = range_sigma_m + range_sigma_per_m * r,  sigma_bearing = bearing_sigma_rad,
// so the covariance grows with range (a marker a few pixels wide far away).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cameras/camera_model.h"
#include "cameras/marker_detector.h"
#include "cameras/scene_renderer.h"
#include "world/geometry.h"
#include "world/pose2.h"

namespace cameras {

struct RelativeDetectionModel {
  double range_sigma_m = 0.05;
  double range_sigma_per_m = 0.02;
  double bearing_sigma_rad = 0.01;
  std::size_t pairs = 0;  // the training pairs it was fitted to

  // The covariance (m^2, detector's frame) of a sighting at `relative`.
  Eigen::Matrix2d covariance(const Eigen::Vector2d& relative) const;
};

// One labelled pair: where the marker is (truth) and where its pixel put it, detector's frame.
struct RelativePair {
  Eigen::Vector2d truth, measured;
};

// The maximum-likelihood fit of the three sigmas to `pairs` (a grid over the
// range terms, the bearing's in closed form). Throws std::invalid_argument
// with fewer than 10 pairs.
RelativeDetectionModel fit_relative_model(const std::vector<RelativePair>& pairs);

// Where a marker seen at `pixel` by a camera mounted at `mount` (robot frame)
// lies on the plane at `marker_height`, in the robot's frame; nothing when
// the ray misses the plane.
std::optional<Eigen::Vector2d> relative_position(const PinholeCamera& mounted_camera, const Eigen::Vector2d& pixel,
                                                 double marker_height);

// Labelled pairs for a camera mounted (pose in the robot's frame) on a robot
// standing at each of `hosts`: `frames` frames each with the robot of
// `appearance` (RendererParams) at a random place in view at least
// `min_range` away, its marker found by `detector`. Deterministic in `seed`.
std::vector<RelativePair> render_relative_pairs(SceneRenderer& renderer, const MarkerDetector& detector,
                                                const world::WorldGeometry& world, const PinholeCamera& mounted_camera,
                                                const std::vector<world::Pose2>& hosts, std::size_t appearance,
                                                int frames, std::uint64_t seed, double min_range = 0.6);

}  // namespace cameras
