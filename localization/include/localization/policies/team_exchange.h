#pragma once
// Information is not counted twice (Fox, Burgard, Kruppa and Thrun 2000,
// section 4.3): robots that see each other again and again while neither
// has moved would multiply the same evidence into both beliefs at every
// frame and make both overconfident. The rule: a detection between two
// robots is integrated only when it is the pair's first, or when since the
// pair's last integrated detection EACH of the two has moved at least
// min_travel_m or turned at least min_turn_rad (its laser then sensed a
// new place, and its belief carries new evidence). Robots are told apart by
// id; the pair is unordered (i seeing j and j seeing i are one exchange).

#include <map>
#include <string>
#include <utility>

#include "world/pose2.h"

namespace localization {

struct TeamExchangeParams {
  double min_travel_m = 0.5;   // metres of odometry since the pair's last exchange
  double min_turn_rad = 0.5;   // or radians of turning
};

class TeamExchangeGate {
 public:
  explicit TeamExchangeGate(const TeamExchangeParams& params = {});

  // Whether a detection between robots `a` and `b` (in either order) may be
  // integrated now; when it may, it is the pair's exchange from now on.
  // Motion is summed along the way (track), so that a robot that drives
  // away and back counts its travel.
  bool admit(const std::string& a, const std::string& b);
  // A robot's odometry reading (its cumulative pose), in time order.
  void track(const std::string& robot, const world::Pose2& odometry);

  // Travel and turning of `robot` since its first reading (metres, radians).
  std::pair<double, double> travelled(const std::string& robot) const;

 private:
  struct Motion {
    bool started = false;
    world::Pose2 last;
    double travel = 0.0, turn = 0.0;  // summed since the first reading
  };
  struct Exchange {
    std::pair<double, double> a, b;  // each robot's (travel, turn) at the pair's last exchange
  };
  TeamExchangeParams params_;
  std::map<std::string, Motion> motion_;
  std::map<std::pair<std::string, std::string>, Exchange> exchanges_;  // by (smaller id, larger id)
};

}  // namespace localization
