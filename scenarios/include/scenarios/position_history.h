#pragma once
// The last few seconds of a stamped position (the stream's reference poses),
// so that a measurement captured before the newest one (a camera frame
// delivered late) can be paired with the position at its capture stamp.

#include <Eigen/Core>
#include <deque>
#include <optional>

namespace scenarios {

class PositionHistory {
 public:
  // Keeps positions up to `span_s` seconds older than the newest one (> 0).
  explicit PositionHistory(double span_s = 5.0);

  // Appends a position at `stamp` (seconds). One older than the newest
  // restarts the history (a log played again): interpolating across it
  // would be wrong.
  void add(double stamp, const Eigen::Vector2d& position);

  // The position at `stamp`: the one kept at that stamp (the latest of
  // equal stamps), else linear between the two around it. Nothing when
  // empty, before the oldest kept or after the newest (no extrapolation).
  std::optional<Eigen::Vector2d> at(double stamp) const;
  std::optional<double> newest_stamp() const;

 private:
  struct Entry {
    double stamp;
    Eigen::Vector2d position;
  };
  double span_;
  std::deque<Entry> entries_;  // stamps ascending
};

}  // namespace scenarios
