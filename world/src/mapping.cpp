#include "world/mapping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace world {
namespace {

// The part of a beam to draw: its length and whether it ends in a hit.
struct BeamExtent {
  double length = 0.0;
  bool hit = false;
  bool used = false;
};

BeamExtent extent_of(double range, const LaserScan& scan, const MappingOptions& o) {
  BeamExtent e;
  if (std::isnan(range) || range < scan.range_min) return e;  // not a measurement
  if (range >= scan.range_max) {
    // No return: free as far as allowed, nothing hit.
    e.length = std::min({o.no_return_range, o.max_range, scan.range_max});
    e.used = e.length > 0.0;
  } else if (range > o.max_range) {
    e.length = o.max_range;
    e.used = true;
  } else {
    e.used = true;
    e.length = range;
    e.hit = true;
  }
  return e;
}

void check(const MappingOptions& o) {
  if (!(o.resolution > 0.0) || !(o.margin >= 0.0) || !(o.max_range > 0.0) || !(o.no_return_range >= 0.0))
    throw std::invalid_argument("mapping: resolution and max_range must be > 0, margin and no_return_range >= 0");
  if (o.free_threshold > o.occupied_threshold)
    throw std::invalid_argument("mapping: free_threshold must not exceed occupied_threshold");
}

}  // namespace

HitMissGrid::HitMissGrid(int width, int height, double resolution, const Eigen::Vector2d& origin)
    : shape_(width, height, resolution, origin, OccupancyGrid::kUnknown),
      hits_(static_cast<std::size_t>(width) * height, 0),
      misses_(static_cast<std::size_t>(width) * height, 0) {}

void HitMissGrid::add_beam(const Eigen::Vector2d& from, double angle_rad, double length, bool hit) {
  // Exact cell traversal (Amanatides & Woo 1987) in cell units.
  const double res = shape_.resolution();
  const Eigen::Vector2d start = (from - shape_.origin()) / res;
  const Eigen::Vector2d dir(std::cos(angle_rad), std::sin(angle_rad));
  const double cells = length / res;
  int col = static_cast<int>(std::floor(start.x()));
  int row = static_cast<int>(std::floor(start.y()));
  const Eigen::Vector2d end = start + dir * cells;
  const int end_col = static_cast<int>(std::floor(end.x()));
  const int end_row = static_cast<int>(std::floor(end.y()));
  const int step_c = dir.x() > 0 ? 1 : -1;
  const int step_r = dir.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_c = dir.x() != 0 ? std::abs(1.0 / dir.x()) : inf;
  const double delta_r = dir.y() != 0 ? std::abs(1.0 / dir.y()) : inf;
  double next_c = dir.x() != 0 ? ((step_c > 0 ? col + 1 - start.x() : start.x() - col) * delta_c) : inf;
  double next_r = dir.y() != 0 ? ((step_r > 0 ? row + 1 - start.y() : start.y() - row) * delta_r) : inf;
  while (true) {
    const bool last = (col == end_col && row == end_row) || std::min(next_c, next_r) > cells;
    if (shape_.in_bounds(col, row)) {
      if (last && hit) {
        ++hits_[index(col, row)];
      } else {
        ++misses_[index(col, row)];
      }
    }
    if (last) break;
    if (next_c < next_r) {
      next_c += delta_c;
      col += step_c;
    } else {
      next_r += delta_r;
      row += step_r;
    }
  }
}

void HitMissGrid::add_scan(const Pose2& robot_pose, const LaserScan& scan, const MappingOptions& o) {
  const Pose2 laser = robot_pose.compose(scan.sensor_pose);
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const BeamExtent e = extent_of(scan.ranges[i], scan, o);
    if (e.used) add_beam(laser.translation(), laser.theta + scan.beam_angle(i), e.length, e.hit);
  }
}

OccupancyGrid HitMissGrid::to_occupancy_grid(const MappingOptions& o) const {
  OccupancyGrid g(shape_.width(), shape_.height(), shape_.resolution(), shape_.origin(), OccupancyGrid::kUnknown);
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const std::uint32_t h = hits(col, row), m = misses(col, row);
      if (h + m == 0) continue;
      const double log_odds = h * o.hit_log_odds + m * o.miss_log_odds;
      if (log_odds >= o.occupied_threshold && h > 0) {
        g.set(col, row, OccupancyGrid::kOccupied);
      } else if (log_odds <= o.free_threshold) {
        g.set(col, row, OccupancyGrid::kFree);
      }
    }
  }
  return g;
}

OccupancyGrid build_occupancy_map(const std::vector<PosedScan>& scans, const MappingOptions& o) {
  check(o);
  if (scans.empty()) throw std::invalid_argument("mapping: no scans");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const PosedScan& ps : scans) {
    const Pose2 laser = ps.robot_pose.compose(ps.scan.sensor_pose);
    lo = lo.cwiseMin(laser.translation());
    hi = hi.cwiseMax(laser.translation());
    for (std::size_t i = 0; i < ps.scan.ranges.size(); ++i) {
      const BeamExtent e = extent_of(ps.scan.ranges[i], ps.scan, o);
      if (!e.used) continue;
      const double a = laser.theta + ps.scan.beam_angle(i);
      const Eigen::Vector2d end = laser.translation() + e.length * Eigen::Vector2d(std::cos(a), std::sin(a));
      lo = lo.cwiseMin(end);
      hi = hi.cwiseMax(end);
    }
  }
  // Whole cells on the resolution's lattice, so two maps of one log line up.
  const Eigen::Vector2d origin = ((lo.array() - o.margin) / o.resolution).floor() * o.resolution;
  const Eigen::Vector2d top = ((hi.array() + o.margin) / o.resolution).ceil() * o.resolution;
  const int width = std::max(1, static_cast<int>(std::lround((top.x() - origin.x()) / o.resolution)));
  const int height = std::max(1, static_cast<int>(std::lround((top.y() - origin.y()) / o.resolution)));
  HitMissGrid grid(width, height, o.resolution, origin);
  for (const PosedScan& ps : scans) grid.add_scan(ps.robot_pose, ps.scan, o);
  return grid.to_occupancy_grid(o);
}

}  // namespace world
