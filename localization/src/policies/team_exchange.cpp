#include "localization/policies/team_exchange.h"

#include <cmath>
#include <stdexcept>

namespace localization {

TeamExchangeGate::TeamExchangeGate(const TeamExchangeParams& params) : params_(params) {
  if (!(params.min_travel_m >= 0.0) || !(params.min_turn_rad >= 0.0))
    throw std::invalid_argument("TeamExchangeGate: thresholds must be >= 0");
}

void TeamExchangeGate::track(const std::string& robot, const world::Pose2& odometry) {
  Motion& m = motion_[robot];
  if (m.started) {
    m.travel += std::hypot(odometry.x - m.last.x, odometry.y - m.last.y);
    m.turn += std::abs(world::normalize_angle(odometry.theta - m.last.theta));
  }
  m.started = true;
  m.last = odometry;
}

std::pair<double, double> TeamExchangeGate::travelled(const std::string& robot) const {
  const auto it = motion_.find(robot);
  return it == motion_.end() ? std::pair<double, double>{0.0, 0.0} : std::pair{it->second.travel, it->second.turn};
}

bool TeamExchangeGate::admit(const std::string& a, const std::string& b) {
  const bool ordered = a < b;
  const std::pair<std::string, std::string> key = ordered ? std::pair{a, b} : std::pair{b, a};
  const std::pair<double, double> now_first = travelled(key.first), now_second = travelled(key.second);
  const auto moved = [&](const std::pair<double, double>& then, const std::pair<double, double>& now) {
    return now.first - then.first >= params_.min_travel_m || now.second - then.second >= params_.min_turn_rad;
  };
  const auto it = exchanges_.find(key);
  if (it != exchanges_.end() && !(moved(it->second.a, now_first) && moved(it->second.b, now_second))) return false;
  exchanges_[key] = {now_first, now_second};
  return true;
}

}  // namespace localization
