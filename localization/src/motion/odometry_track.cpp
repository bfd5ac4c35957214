#include "localization/motion/odometry_track.h"

#include <cmath>

namespace localization {

void OdometryTrack::add(const world::OdometryReading& reading) {
  if (latest_) {
    const world::Pose2 d = latest_->between(reading.pose);
    path_xy_ += std::hypot(d.x, d.y);
    path_theta_ += std::abs(d.theta);
  } else {
    at_update_ = reading.pose;
  }
  latest_ = reading.pose;
  history_.add(reading);
}

std::optional<world::Pose2> OdometryTrack::from_update_to(double stamp) const {
  if (history_.empty()) return since_update();
  const std::optional<world::Pose2> then = history_.at(stamp);
  if (!then) return std::nullopt;
  // particle_now = particle ⊕ (odom_update⁻¹ ⊕ odom_now) and
  // particle_then = particle_now ⊕ (odom_then⁻¹ ⊕ odom_now)⁻¹: the latest
  // reading cancels, leaving odom_update⁻¹ ⊕ odom_then (robot frame).
  return at_update_.between(*then);
}

std::optional<OdometryTrack::Motion> OdometryTrack::take_motion() {
  std::optional<Motion> m;
  if (latest_) {
    m = Motion{at_update_, *latest_, path_xy_, path_theta_};
    at_update_ = *latest_;
  }
  path_xy_ = path_theta_ = 0.0;
  return m;
}

}  // namespace localization
