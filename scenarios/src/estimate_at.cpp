#include "scenarios/estimate_at.h"

#include <limits>

namespace scenarios {

// Why the estimate of now moved back, and not a history of estimates kept as
// the stream goes (say, one after each odometry reading, interpolated):
//   - it is the pose the filter itself weighs that frame's detection at
//     (Mcl::apply_log_likelihood_at moves each particle back by the same
//     odometry), so a pair and the filter's use of the same pixel agree;
//   - it is the latest belief about the robot's pose then, which has seen the
//     scans between the capture and now, not the older belief of that time;
//   - it needs nothing fed alongside the stream and clusters no particles per
//     reading (estimate() is the costly part): the filter keeps the odometry.
std::optional<localization::Estimate> estimate_at(const localization::Mcl& filter, double stamp) {
  localization::Estimate e = filter.estimate();
  const std::optional<world::Pose2> newest = filter.odometry_at(std::numeric_limits<double>::infinity());
  if (!newest) return e;  // no odometry: the filter takes poses as now too
  const std::optional<world::Pose2> then = filter.odometry_at(stamp);
  if (!then) return std::nullopt;
  // At or after the newest reading, or no motion since: the same bits as estimate().
  if (then->x == newest->x && then->y == newest->y && then->theta == newest->theta) return e;
  // estimate() is cluster ⊕ (odom_update⁻¹ ⊕ odom_newest); the pose at the
  // stamp is cluster ⊕ (odom_update⁻¹ ⊕ odom_then), i.e. the estimate ⊕
  // (odom_newest⁻¹ ⊕ odom_then), in the robot's frame.
  const world::Pose2 back = newest->between(*then);
  for (localization::Cluster& c : e.clusters) c.mean = c.mean.compose(back);
  if (!e.clusters.empty()) e.pose = e.clusters.front().mean;
  return e;
}

}  // namespace scenarios
