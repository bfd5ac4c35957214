#pragma once
// The odometry as the filter reads it: the reading at the last update, the
// latest one, the path between them, and the last seconds of readings (for
// measurements captured before the latest reading).

#include <optional>

#include "localization/motion/odometry_history.h"
#include "world/measurements.h"
#include "world/pose2.h"

namespace localization {

class OdometryTrack {
 public:
  explicit OdometryTrack(double history_seconds) : history_(history_seconds) {}

  void add(const world::OdometryReading& reading);
  // Whether any reading came (without odometry the particles never move).
  bool any() const { return latest_.has_value(); }

  // The motion since the last update, in the robot frame then (what moves a
  // particle of the last update to the robot's pose now); none without odometry.
  world::Pose2 since_update() const { return at_update_.between(latest_ ? *latest_ : world::Pose2()); }
  // The motion from the last update to the odometry at `stamp` (what moves a
  // particle to its pose at `stamp`), interpolated in the history; nothing
  // when `stamp` is older than the history, since_update() without odometry.
  std::optional<world::Pose2> from_update_to(double stamp) const;
  // The odometry pose at `stamp` (OdometryHistory::at).
  std::optional<world::Pose2> at(double stamp) const { return history_.at(stamp); }
  // The odometry's path since the last update: summed increment lengths
  // (metres) and turns (radians).
  double path_xy() const { return path_xy_; }
  double path_theta() const { return path_theta_; }

  // What an update takes: the odometry poses at the last update and now,
  // and the path between them. The track starts again at the latest reading.
  struct Motion {
    world::Pose2 from, to;
    double path_xy = 0.0, path_theta = 0.0;
  };
  // Nothing without odometry (the path is forgotten either way).
  std::optional<Motion> take_motion();

 private:
  std::optional<world::Pose2> latest_;
  world::Pose2 at_update_;
  double path_xy_ = 0.0, path_theta_ = 0.0;
  OdometryHistory history_;
};

}  // namespace localization
