#include "localization/motion/odometry_history.h"

#include <algorithm>
#include <cassert>

namespace localization {

OdometryHistory::OdometryHistory(double span) : span_(span) { assert(span > 0.0); }

void OdometryHistory::add(const world::OdometryReading& reading) {
  if (!readings_.empty() && reading.stamp < readings_.back().stamp) readings_.clear();
  readings_.push_back(reading);
  // Keep the newest reading older than the span too, so a stamp exactly
  // `span` old still has a reading on each side.
  while (readings_.size() > 2 && readings_[1].stamp < reading.stamp - span_) readings_.pop_front();
}

std::optional<world::Pose2> OdometryHistory::at(double stamp) const {
  if (readings_.empty() || stamp < readings_.front().stamp) return std::nullopt;
  if (stamp >= readings_.back().stamp) return readings_.back().pose;
  // First reading strictly after `stamp`; the one before is at or before it.
  const auto after = std::upper_bound(readings_.begin(), readings_.end(), stamp,
                                      [](double s, const world::OdometryReading& r) { return s < r.stamp; });
  const world::OdometryReading& b = *after;
  const world::OdometryReading& a = *(after - 1);
  const double dt = b.stamp - a.stamp;
  if (dt <= 0.0) return a.pose;
  const double f = (stamp - a.stamp) / dt;
  return world::Pose2(a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
                      a.pose.theta + f * world::angle_difference(b.pose.theta, a.pose.theta));
}

}  // namespace localization
