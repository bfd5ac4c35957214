// dsmcl: the command line. Exit codes: 0 success, 2 bad input (one line on
// stderr naming file, line or key), 1 internal error.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.h"
#include "world/input_error.h"

int main(int argc, char** argv) {
  CLI::App app{"dsmcl: Monte Carlo localization with distributed environmental cameras"};
  app.set_version_flag("--version", std::string("dsmcl ") + DSMCL_VERSION);
  app.require_subcommand(0, 1);

  tools::WorldCommandOptions world_opts;
  CLI::App* world_cmd = app.add_subcommand("world", "Draw a world file, a map or a generated world to PNG (bird's-eye)");
  world_cmd->add_option("--world", world_opts.world_file, "World geometry YAML or map_server map YAML");
  world_cmd->add_option("--generator", world_opts.generator, "Generator: office, corridor, symmetric_corridor");
  world_cmd->add_option("--param", world_opts.params, "Generator parameter key=value (repeatable)");
  world_cmd->add_option("--out", world_opts.out_png, "PNG to write")->required();
  world_cmd->add_option("--save-map", world_opts.save_map, "Also write the occupancy grid as map_server YAML + PGM");
  world_cmd->add_option("--save-world", world_opts.save_world, "Also write the generated world as world YAML");
  world_cmd->add_option("--resolution", world_opts.resolution, "Grid resolution in metres per cell")->capture_default_str();
  world_cmd->add_option("--ppm", world_opts.pixels_per_metre, "Picture scale in pixels per metre")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help/version with exit 0 and usage errors with a message.
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (app.got_subcommand(world_cmd)) return tools::run_world_command(world_opts);
    std::cout << app.help();
    return 0;
  } catch (const world::InputError& e) {
    std::cerr << "dsmcl: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dsmcl: internal error: " << e.what() << "\n";
    return 1;
  }
}
