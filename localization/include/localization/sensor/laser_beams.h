#pragma once
// The beams of one scan that a laser model uses: evenly subsampled, invalid
// readings dropped, each with its angle and end point in the robot frame.

#include <cstddef>
#include <vector>

#include "world/measurements.h"

namespace localization {

struct LaserBeam {
  double range = 0.0;   // metres; equals the effective maximum range for a max-range reading
  double angle = 0.0;   // radians, beam direction in the robot frame (sensor yaw included)
  double end_x = 0.0;   // metres, beam end point in the robot frame
  double end_y = 0.0;
  bool max_range = false;  // no return: the reading was >= the effective maximum range
  std::size_t index = 0;   // the reading's index in the scan
};

// The maximum range a model uses: `configured` when > 0 and below the scan's,
// else the scan's range_max.
double effective_max_range(const world::LaserScan& scan, double configured);

// At most `max_beams` beams (0: all) at evenly spaced indices over the whole
// scan (first and last included). Readings that are NaN or below range_min
// are dropped; readings >= max_range (or +inf) are max-range readings, kept
// only when `keep_max_range`.
std::vector<LaserBeam> select_beams(const world::LaserScan& scan, int max_beams, double max_range,
                                    bool keep_max_range);

}  // namespace localization
