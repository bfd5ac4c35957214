#include "scenarios/position_history.h"

#include <algorithm>
#include <cassert>

namespace scenarios {

PositionHistory::PositionHistory(double span_s) : span_(span_s) { assert(span_s > 0.0); }

void PositionHistory::add(double stamp, const Eigen::Vector2d& position) {
  if (!entries_.empty() && stamp < entries_.back().stamp) entries_.clear();
  entries_.push_back({stamp, position});
  // Keep the newest entry older than the span too, so a stamp exactly
  // `span` old still has an entry on each side.
  while (entries_.size() > 2 && entries_[1].stamp < stamp - span_) entries_.pop_front();
}

std::optional<Eigen::Vector2d> PositionHistory::at(double stamp) const {
  if (entries_.empty() || stamp < entries_.front().stamp || stamp > entries_.back().stamp) return std::nullopt;
  // First entry strictly after `stamp`; the one before is at or before it.
  const auto after = std::upper_bound(entries_.begin(), entries_.end(), stamp,
                                      [](double s, const Entry& e) { return s < e.stamp; });
  const Entry& a = *(after - 1);
  if (a.stamp == stamp || after == entries_.end()) return a.position;
  const Entry& b = *after;
  const double f = (stamp - a.stamp) / (b.stamp - a.stamp);
  return (1.0 - f) * a.position + f * b.position;
}

std::optional<double> PositionHistory::newest_stamp() const {
  if (entries_.empty()) return std::nullopt;
  return entries_.back().stamp;
}

}  // namespace scenarios
