#include "localization/sensor/laser_beams.h"

#include <cmath>

namespace localization {

double effective_max_range(const world::LaserScan& scan, double configured) {
  return configured > 0.0 && configured < scan.range_max ? configured : scan.range_max;
}

std::vector<LaserBeam> select_beams(const world::LaserScan& scan, int max_beams, double max_range,
                                    bool keep_max_range) {
  std::vector<LaserBeam> beams;
  const std::size_t n = scan.ranges.size();
  if (n == 0) return beams;
  const std::size_t wanted = max_beams <= 0 || static_cast<std::size_t>(max_beams) >= n ? n
                                                                                         : static_cast<std::size_t>(max_beams);
  beams.reserve(wanted);
  const world::Pose2& s = scan.sensor_pose;
  for (std::size_t k = 0; k < wanted; ++k) {
    // Evenly spread over the scan, first and last beam included.
    const std::size_t i = wanted == 1 ? n / 2
                                      : static_cast<std::size_t>(std::llround(static_cast<double>(k) * (n - 1) / (wanted - 1)));
    double r = scan.ranges[i];
    if (std::isnan(r) || r < scan.range_min) continue;
    LaserBeam b;
    b.max_range = r >= max_range;
    if (b.max_range && !keep_max_range) continue;
    if (b.max_range) r = max_range;
    b.range = r;
    b.index = i;
    b.angle = s.theta + scan.beam_angle(i);
    b.end_x = s.x + r * std::cos(b.angle);
    b.end_y = s.y + r * std::sin(b.angle);
    beams.push_back(b);
  }
  return beams;
}

}  // namespace localization
