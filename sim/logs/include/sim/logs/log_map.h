#pragma once
// A map from a log's scans at its reference poses (mapping with known poses,
// world/mapping.h): what `dsmcl map` writes in map_server format.

#include <cstddef>
#include <string>
#include <vector>

#include "world/mapping.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace sim {

// Each scan of `stream` with the reference pose at its stamp: the reference
// pose just before or just after it in the stream with the scan's own stamp
// (the corrected layout writes it right before the scan), else linear between
// the two around it when they are at most `max_gap_s` apart. Stream order,
// not stamps alone, because clamped stamps can repeat.
std::vector<world::PosedScan> scans_at_reference_poses(const std::vector<world::Measurement>& stream,
                                                       double max_gap_s);

struct LogMap {
  world::OccupancyGrid grid;
  std::size_t scans = 0;       // in the log
  std::size_t posed = 0;       // of those, with a reference pose: in the map
  std::size_t references = 0;  // reference poses in the log
};

// The map of a CARMEN log with reference poses (a corrected log, or TRUEPOS
// lines), or of a ROS 2 bag with a PoseStamped topic, `resolution` metres
// per cell. Throws world::InputError for a ROS 1 bag or a log whose scans
// pair with no reference pose, a resolution <= 0, and what the player refuses.
LogMap map_from_log(const std::string& log, double resolution);

}  // namespace sim
