// `dsmcl map`: scans at reference poses -> occupancy grid -> map_server files.

#include "map_command.h"

#include <iostream>
#include <memory>

#include "sim/logs/log_map.h"
#include "world/atomic_file.h"
#include "world/input_error.h"
#include "world/map_server.h"

namespace tools {

int run_map_command(const MapCommandOptions& o) {
  if (o.log.empty()) throw world::InputError("dsmcl map", 0, "--log", "expected a log file");
  if (o.out_yaml.empty()) throw world::InputError("dsmcl map", 0, "--out", "expected the map YAML to write");
  if (!(o.resolution > 0.0)) throw world::InputError("dsmcl map", 0, "--resolution", "expected a number > 0");
  world::check_output_file(o.out_yaml);  // before a log that may take seconds to read
  const sim::LogMap map = sim::map_from_log(o.log, o.resolution);
  const world::OccupancyGrid& grid = map.grid;
  world::save_map_server(grid, o.out_yaml);
  std::cout << "map: " << grid.width() << " x " << grid.height() << " cells at " << grid.resolution() << " m from "
            << map.posed << " scans (" << map.scans - map.posed << " without a reference pose skipped); "
            << grid.count(world::OccupancyGrid::kOccupied) << " occupied, " << grid.count(world::OccupancyGrid::kFree)
            << " free; wrote " << o.out_yaml << "\n";
  return 0;
}
Command map_command() {
  auto o = std::make_shared<MapCommandOptions>();
  Command c("map", "Build an occupancy map (map_server YAML + PGM) from a log with reference poses",
            [o] { return run_map_command(*o); });
  c.example("dsmcl map --log ../shared/data/real/intel_lab/intel-corrected.log --out intel.yaml");
  c.option("--log", o->log, "CARMEN log with reference poses, or ROS 2 bag with a PoseStamped topic").required();
  c.option("--out", o->out_yaml, "Map YAML to write (the PGM goes beside it)").required();
  c.option("--resolution", o->resolution, "Metres per cell").show_default();
  return c;
}

}  // namespace tools
