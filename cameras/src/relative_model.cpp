#include "cameras/relative_model.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "cameras/camera_config.h"
#include "cameras/training.h"
#include "world/random.h"

namespace cameras {

Eigen::Matrix2d RelativeDetectionModel::covariance(const Eigen::Vector2d& relative) const {
  const double r = relative.norm();
  const double sr = range_sigma_m + range_sigma_per_m * r;
  const double sb = std::max(r, 0.1) * bearing_sigma_rad;  // across the line of sight, metres
  const Eigen::Vector2d along = r > 1e-9 ? Eigen::Vector2d(relative / r) : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-along.y(), along.x());
  return sr * sr * along * along.transpose() + sb * sb * across * across.transpose();
}

RelativeDetectionModel fit_relative_model(const std::vector<RelativePair>& pairs) {
  if (pairs.size() < 10) throw std::invalid_argument("a relative detection model needs at least 10 pairs");
  std::vector<double> range, range_error;
  double bearing_sq = 0.0;
  for (const RelativePair& p : pairs) {
    const double r = p.truth.norm();
    range.push_back(r);
    range_error.push_back(p.measured.norm() - r);
    const double b = std::atan2(p.truth.x() * p.measured.y() - p.truth.y() * p.measured.x(), p.truth.dot(p.measured));
    bearing_sq += b * b;
  }
  RelativeDetectionModel m;
  m.pairs = pairs.size();
  m.bearing_sigma_rad = std::max(std::sqrt(bearing_sq / static_cast<double>(pairs.size())), 1e-4);
  // Negative log-likelihood of the range errors over a log-spaced grid of
  // (a, b): sum log(a + b r) + e^2 / (2 (a + b r)^2). Two parameters, a few
  // hundred pairs: the grid is exact enough and has no starting point to pick.
  double best = INFINITY;
  for (int i = 0; i <= 60; ++i) {
    const double a = 0.002 * std::pow(250.0, i / 60.0);  // 2 mm .. 0.5 m
    for (int j = 0; j <= 60; ++j) {
      const double b = j == 0 ? 0.0 : 0.001 * std::pow(200.0, (j - 1) / 59.0);  // 0, 1 mm/m .. 0.2 m/m
      double nll = 0.0;
      for (std::size_t k = 0; k < range.size(); ++k) {
        const double s = a + b * range[k];
        nll += std::log(s) + range_error[k] * range_error[k] / (2.0 * s * s);
      }
      if (nll < best) best = nll, m.range_sigma_m = a, m.range_sigma_per_m = b;
    }
  }
  return m;
}

std::optional<Eigen::Vector2d> relative_position(const PinholeCamera& mounted_camera, const Eigen::Vector2d& pixel,
                                                 double marker_height) {
  const auto p = mounted_camera.back_project_to_plane(pixel, marker_height);
  if (!p) return std::nullopt;
  return p->head<2>();
}

std::vector<RelativePair> render_relative_pairs(SceneRenderer& renderer, const MarkerDetector& detector,
                                                const world::WorldGeometry& world, const PinholeCamera& mounted,
                                                const std::vector<world::Pose2>& hosts, std::size_t appearance,
                                                int frames, std::uint64_t seed, double min_range) {
  std::mt19937_64 rng(seed);
  std::vector<RelativePair> pairs;
  const RobotAppearance& look = renderer.params().robot;  // every robot's body and marker plane are alike
  for (const world::Pose2& host : hosts) {
    const PinholeCamera camera(mounted.intrinsics(), mounted_pose(mounted.pose(), host));
    for (int i = 0; i < frames; ++i) {
      std::optional<world::Pose2> target;
      for (int tries = 0; tries < 20 && !target; ++tries) {
        target = random_pose_in_view(camera, world, look, rng);
        const double apart = target ? (target->translation() - host.translation()).norm() : 0.0;
        if (target && apart < std::max(min_range, 2.0 * look.footprint_radius)) target.reset();
      }
      if (!target) continue;
      DynamicScene scene;
      scene.robot = *target;
      scene.robot_appearance = appearance;
      const auto marker = detector.detect(renderer.render(camera, scene));
      if (!marker) continue;
      const auto measured = relative_position(mounted, marker->centre, look.marker_height());
      if (!measured) continue;
      pairs.push_back({host.between(*target).translation(), *measured});
    }
  }
  return pairs;
}

}  // namespace cameras
