#include "cameras/visibility.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "cameras/camera_model.h"

namespace cameras {
namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Parameter t in [0, 1] along a->b where it crosses segment p->q, if it does.
bool segment_crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p,
                      const Eigen::Vector2d& q, double& t) {
  const Eigen::Vector2d r = b - a, s = q - p;
  const double denom = cross2(r, s);
  if (std::abs(denom) < 1e-15) return false;  // parallel: the neighbouring edges decide
  t = cross2(p - a, s) / denom;
  const double u = cross2(p - a, r) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

}  // namespace

LineOfSight::LineOfSight(const world::WorldGeometry& world) {
  for (const world::Footprint& f : world.footprints()) {
    if (f.vertices.size() < 3 || f.height <= 0.0) continue;
    Prism p{f.vertices, f.vertices[0], f.vertices[0], f.height};
    for (const auto& v : f.vertices) {
      p.lo = p.lo.cwiseMin(v);
      p.hi = p.hi.cwiseMax(v);
    }
    prisms_.push_back(std::move(p));
  }
}

bool LineOfSight::clear(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  const Eigen::Vector2d a = from.head<2>(), b = to.head<2>();
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (const Prism& p : prisms_) {
    if (p.hi.x() < lo.x() || p.hi.y() < lo.y() || p.lo.x() > hi.x() || p.lo.y() > hi.y()) continue;
    if (std::min(from.z(), to.z()) >= p.height) continue;
    if (world::point_in_polygon(a, p.outline)) continue;
    if (to.z() < p.height && world::point_in_polygon(b, p.outline)) return false;
    // The segment enters the prism through a side face below the top iff it
    // crosses an edge of the outline at a height below the top.
    const std::size_t n = p.outline.size();
    for (std::size_t i = 0; i < n; ++i) {
      double t = 0.0;
      if (segment_crossing(a, b, p.outline[i], p.outline[(i + 1) % n], t) &&
          from.z() + t * (to.z() - from.z()) < p.height)
        return false;
    }
  }
  return true;
}

bool FloorRegion::contains(const Eigen::Vector2d& point) const {
  // Islands inside holes are outer boundaries again: count the nesting.
  int depth = 0;
  for (const auto& poly : outer) depth += world::point_in_polygon(point, poly) ? 1 : 0;
  for (const auto& poly : holes) depth -= world::point_in_polygon(point, poly) ? 1 : 0;
  return depth > 0;
}

double FloorRegion::area() const {
  double a = 0.0;
  for (const auto& poly : outer) a += std::abs(world::signed_area(poly));
  for (const auto& poly : holes) a -= std::abs(world::signed_area(poly));
  return a;
}

FloorRegion visible_floor_region(const PinholeCamera& camera, const world::WorldGeometry& world,
                                 const VisibleFloorParams& params) {
  FloorRegion region;
  world::Bounds bounds = world.bounds();
  const Eigen::Vector3d eye = camera.pose().position;
  if (std::isfinite(params.max_range)) {
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(params.max_range);
    bounds.min = bounds.min.cwiseMax(Eigen::Vector2d(eye.head<2>() - reach));
    bounds.max = bounds.max.cwiseMin(Eigen::Vector2d(eye.head<2>() + reach));
  }
  const double res = params.resolution;
  const int cols = static_cast<int>(std::ceil((bounds.max.x() - bounds.min.x()) / res));
  const int rows = static_cast<int>(std::ceil((bounds.max.y() - bounds.min.y()) / res));
  if (cols <= 0 || rows <= 0) return region;
  const LineOfSight sight(world);
  // One pixel of border so that traced contours never touch the mask's edge.
  cv::Mat mask = cv::Mat::zeros(rows + 2, cols + 2, CV_8U);
  auto cell_centre = [&](double col, double row) {
    return Eigen::Vector2d(bounds.min.x() + (col + 0.5) * res, bounds.min.y() + (row + 0.5) * res);
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Eigen::Vector2d xy = cell_centre(c, r);
      const Eigen::Vector3d p(xy.x(), xy.y(), params.plane_height);
      if ((xy - eye.head<2>()).norm() > params.max_range) continue;
      if (camera.in_view(p) && sight.clear(eye, p)) mask.at<std::uint8_t>(r + 1, c + 1) = 255;
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    std::vector<cv::Point> simple;
    cv::approxPolyDP(contours[i], simple, 0.7, true);
    if (simple.size() < 3) continue;
    std::vector<Eigen::Vector2d> poly;
    for (const cv::Point& q : simple) poly.push_back(cell_centre(q.x - 1, q.y - 1));
    if (world::signed_area(poly) < 0.0) std::reverse(poly.begin(), poly.end());
    // RETR_CCOMP: contours with a parent are holes of that parent.
    (hierarchy[i][3] >= 0 ? region.holes : region.outer).push_back(std::move(poly));
  }
  return region;
}

}  // namespace cameras
