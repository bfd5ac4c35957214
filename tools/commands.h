#pragma once
// The dsmcl sub-commands. Each returns the process exit code and throws
// world::InputError for bad input (main turns it into one line and exit 2).

#include <string>
#include <vector>

namespace tools {

struct WorldCommandOptions {
  std::string world_file;             // world geometry YAML or map_server YAML
  std::string generator;              // or a generator name
  std::vector<std::string> params;    // generator parameters, key=value
  std::string out_png;                // bird's-eye picture
  std::string save_map;               // optional map_server YAML to write
  std::string save_world;             // optional world YAML to write (generators)
  double resolution = 0.05;           // metres per cell when rasterizing
  double pixels_per_metre = 40.0;
};
int run_world_command(const WorldCommandOptions& options);

}  // namespace tools
