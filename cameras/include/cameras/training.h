#pragma once
// Training data for the marker detector, made by rendering: the robot placed
// at random free floor positions in each camera's view, each frame paired
// with its true marker mask. Nothing is labelled by hand.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "cameras/camera_model.h"
#include "cameras/marker_detector.h"
#include "cameras/scene_renderer.h"
#include "world/geometry.h"
#include "world/pose2.h"

namespace cameras {


// True when a robot of `body_radius` (metres) centred at `xy` overlaps no footprint.
bool robot_fits(const world::WorldGeometry& world, const Eigen::Vector2d& xy, double body_radius);

// A robot pose (random heading) whose marker centre is in the camera's image
// with a clear line of sight past the static world, and whose body overlaps
// no obstacle, found by back-projecting random pixels onto the marker's
// plane; nothing after `attempts` misses.
std::optional<world::Pose2> random_pose_in_view(const PinholeCamera& camera, const world::WorldGeometry& world,
                                                const RobotAppearance& robot, std::mt19937_64& rng,
                                                int attempts = 200);

// frames_per_camera rendered frames per camera with their marker labels
// (render_marker_mask with occlusion), the labelled robot in `appearance`
// (RendererParams: 0 the robot, k its k-th teammate). Deterministic in `seed`.
std::vector<LabelledFrame> render_training_frames(SceneRenderer& renderer, const world::WorldGeometry& world,
                                                  const std::vector<PinholeCamera>& cameras, int frames_per_camera,
                                                  std::uint64_t seed, std::size_t appearance = 0);

}  // namespace cameras
