#include "cameras/training.h"

#include <algorithm>
#include <cmath>
#include "world/random.h"

namespace cameras {

namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

bool robot_fits(const world::WorldGeometry& world, const Eigen::Vector2d& xy, double body_radius) {
  for (const world::Footprint& f : world.footprints()) {
    if (f.vertices.size() < 3) continue;
    if (world::point_in_polygon(xy, f.vertices)) return false;
    for (std::size_t i = 0; i < f.vertices.size(); ++i)
      if (distance_to_segment(xy, f.vertices[i], f.vertices[(i + 1) % f.vertices.size()]) < body_radius) return false;
  }
  return true;
}

std::optional<world::Pose2> random_pose_in_view(const PinholeCamera& camera, const world::WorldGeometry& world,
                                                const RobotAppearance& robot, std::mt19937_64& rng, int attempts) {
  const CameraIntrinsics& k = camera.intrinsics();
  const LineOfSight sight(world);
  for (int i = 0; i < attempts; ++i) {
    const Eigen::Vector2d pixel(world::uniform01(rng) * k.width - 0.5, world::uniform01(rng) * k.height - 0.5);
    const double heading = (2.0 * world::uniform01(rng) - 1.0) * M_PI;
    const auto p = camera.back_project_to_plane(pixel, robot.marker_height());
    if (!p || !robot_fits(world, p->head<2>(), robot.footprint_radius)) continue;
    if (!sight.clear(camera.pose().position, *p)) continue;  // a wall or furniture in between
    return world::Pose2(p->x(), p->y(), heading);
  }
  return std::nullopt;
}

std::vector<LabelledFrame> render_training_frames(SceneRenderer& renderer, const world::WorldGeometry& world,
                                                  const std::vector<PinholeCamera>& cameras, int frames_per_camera,
                                                  std::uint64_t seed, std::size_t appearance) {
  std::mt19937_64 rng(seed);
  std::vector<LabelledFrame> frames;
  for (const PinholeCamera& camera : cameras) {
    for (int i = 0; i < frames_per_camera; ++i) {
      DynamicScene scene;
      scene.robot = random_pose_in_view(camera, world, renderer.params().robot, rng);
      if (!scene.robot) break;  // this camera sees no free floor
      scene.robot_appearance = appearance;
      frames.push_back({renderer.render(camera, scene), renderer.render_marker_mask(camera, scene)});
    }
  }
  return frames;
}

}  // namespace cameras
