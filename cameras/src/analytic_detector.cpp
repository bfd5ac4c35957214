#include "cameras/analytic_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "world/random.h"

namespace cameras {
namespace {

double equivalent_diameter(const std::vector<cv::Point2f>& outline) {
  return 2.0 * std::sqrt(std::abs(cv::contourArea(outline)) / M_PI);
}

}  // namespace

std::optional<double> marker_diameter_px(const PinholeCamera& camera, const RobotAppearance& robot,
                                         const world::Pose2& pose) {
  std::vector<cv::Point2f> projected;
  for (const Eigen::Vector3d& p : marker_outline(robot, pose)) {
    const auto q = camera.project(p);
    if (!q) return std::nullopt;
    projected.emplace_back(static_cast<float>(q->x()), static_cast<float>(q->y()));
  }
  return equivalent_diameter(projected);
}

AnalyticDetector::AnalyticDetector(const world::WorldGeometry& world, const RobotAppearance& robot,
                                   const AnalyticDetectorParams& params, std::uint64_t seed)
    : robot_(robot), params_(params), sight_(world), rng_(seed) {}

std::optional<MarkerDetection> AnalyticDetector::detect(const PinholeCamera& camera, const world::Pose2& true_pose) {
  const Eigen::Vector3d centre = marker_centre(robot_, true_pose);
  const auto pixel = camera.project(centre);
  if (!pixel || !camera.in_image(*pixel) || !sight_.clear(camera.pose().position, centre)) return std::nullopt;
  const std::vector<Eigen::Vector3d> outline = marker_outline(robot_, true_pose);
  std::vector<cv::Point2f> projected;
  int inside = 0;
  for (const Eigen::Vector3d& p : outline) {
    const auto q = camera.project(p);
    if (!q) return std::nullopt;  // part of the marker behind the camera
    inside += camera.in_image(*q) ? 1 : 0;
    projected.emplace_back(static_cast<float>(q->x()), static_cast<float>(q->y()));
  }
  float lo_u = projected[0].x, hi_u = lo_u, lo_v = projected[0].y, hi_v = lo_v;
  for (const cv::Point2f& q : projected)
    lo_u = std::min(lo_u, q.x), hi_u = std::max(hi_u, q.x), lo_v = std::min(lo_v, q.y), hi_v = std::max(hi_v, q.y);
  const double extent = std::max(hi_u - lo_u, hi_v - lo_v);
  if (inside < params_.min_visible_fraction * static_cast<double>(outline.size()) || extent < params_.min_size_px)
    return std::nullopt;
  MarkerDetection d;
  // Both draws always, so one frame's visibility never shifts the next frame's noise.
  const double du = world::standard_normal(rng_), dv = world::standard_normal(rng_);
  d.centre = *pixel + params_.pixel_noise_stddev * Eigen::Vector2d(du, dv);
  d.size_px = equivalent_diameter(projected);
  d.confidence = 1.0;
  return d;
}

}  // namespace cameras
