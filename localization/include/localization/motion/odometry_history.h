#pragma once
// The last few seconds of odometry readings, so that a measurement captured
// before the latest reading (a camera frame delivered late) can be weighed
// at the pose the robot had when it was captured.

#include <deque>
#include <optional>

#include "world/measurements.h"

namespace localization {

class OdometryHistory {
 public:
  // Keeps readings up to `span` seconds older than the newest one (> 0).
  explicit OdometryHistory(double span = 5.0);

  // Appends a reading. One older than the newest restarts the history (a
  // log played again, a clock reset): interpolating across it would be wrong.
  void add(const world::OdometryReading& reading);
  void clear() { readings_.clear(); }

  // The odometry pose at `stamp` (seconds), linear between the two readings
  // around it (heading along the shorter arc); the newest pose for a stamp
  // at or after it (no extrapolation). Nothing when empty or when `stamp`
  // is older than the oldest reading kept.
  std::optional<world::Pose2> at(double stamp) const;

  bool empty() const { return readings_.empty(); }
  std::size_t size() const { return readings_.size(); }
  double oldest_stamp() const { return readings_.front().stamp; }  // not empty
  double newest_stamp() const { return readings_.back().stamp; }   // not empty
  double span() const { return span_; }

 private:
  double span_;
  std::deque<world::OdometryReading> readings_;  // stamps ascending
};

}  // namespace localization
