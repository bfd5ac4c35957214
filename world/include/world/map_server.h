#pragma once
// The ROS map_server map format: a YAML file (image, resolution, origin,
// negate, occupied_thresh, free_thresh, mode) beside a PGM/PNG image whose top
// row is the map's highest y. http://wiki.ros.org/map_server

#include <string>

#include "world/occupancy_grid.h"

namespace world {

// Throws InputError (file, line, key) for a broken YAML, a missing image or bad values.
OccupancyGrid load_map_server(const std::string& yaml_path);

// Writes <yaml_path> and its image (same stem, .pgm) atomically; values as
// map_saver writes them: occupied 0, free 254, unknown 205.
void save_map_server(const OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace world
