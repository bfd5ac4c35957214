#include "sim/obstacle_path.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace sim {

ObstaclePath::ObstaclePath(std::vector<Eigen::Vector2d> waypoints, ObstacleConfig::Mode mode) {
  assert(!waypoints.empty());
  points_ = waypoints;
  if (mode == ObstacleConfig::Mode::kPingPong)
    for (std::size_t i = waypoints.size() - 1; i-- > 0;) points_.push_back(waypoints[i]);
  else
    points_.push_back(waypoints.front());
  cumulative_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (points_[i] - points_[i - 1]).norm());
  cycle_ = cumulative_.back();
}

Eigen::Vector2d ObstaclePath::position_at(double distance) const {
  if (!(cycle_ > 0.0)) return points_.front();
  double d = std::fmod(distance, cycle_);
  if (d < 0.0) d += cycle_;
  // First point whose cumulative distance exceeds d: d lies on the segment before it.
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), d);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - cumulative_.begin()), points_.size() - 1);
  const double length = cumulative_[i] - cumulative_[i - 1];
  const double t = length > 0.0 ? (d - cumulative_[i - 1]) / length : 0.0;
  return points_[i - 1] + t * (points_[i] - points_[i - 1]);
}

}  // namespace sim
