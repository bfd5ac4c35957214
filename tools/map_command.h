#pragma once
// `dsmcl map --log FILE --out MAP.yaml [--resolution 0.05]`: an occupancy
// grid from a log's scans at its reference poses (mapping with known poses,
// world/mapping.h), written in ROS map_server format.

#include <string>

#include "command.h"

namespace tools {

struct MapCommandOptions {
  std::string log;       // a CARMEN log with reference poses (corrected layout or TRUEPOS lines)
  std::string out_yaml;  // map_server YAML; the PGM goes beside it with the same stem
  double resolution = 0.05;  // metres per cell
};

// Returns the exit code (0). Throws world::InputError for a log without
// reference poses (a ROS bag, a raw CARMEN log), bad options or bad input.
int run_map_command(const MapCommandOptions& options);
// The command-line options of `dsmcl map` (command.h).
Command map_command();

}  // namespace tools
