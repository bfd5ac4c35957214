// `dsmcl world`: load or generate a world, rasterize it, draw it.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.h"
#include "world/atomic_file.h"
#include "world/generator_config.h"
#include "world/grid_limits.h"
#include "world/input_error.h"
#include "world/map_canvas.h"
#include "world/map_server.h"
#include "world/yaml_reader.h"

namespace tools {

int run_world_command(const WorldCommandOptions& o) {
  if (o.world_file.empty() == o.generator.empty())
    throw world::InputError("dsmcl world", 0, "", "give exactly one of --world FILE or --generator NAME");
  if (o.resolution <= 0.0) throw world::InputError("dsmcl world", 0, "--resolution", "expected a number > 0");
  if (o.pixels_per_metre <= 0.0) throw world::InputError("dsmcl world", 0, "--ppm", "expected a number > 0");

  std::optional<world::WorldGeometry> geometry;
  world::OccupancyGrid grid;
  if (!o.generator.empty()) {
    std::string text;
    for (const auto& kv : o.params) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw world::InputError("dsmcl world", 0, "--param", "expected key=value, got '" + kv + "'");
      text += kv.substr(0, eq) + ": " + kv.substr(eq + 1) + "\n";
    }
    const world::YamlNode params = world::YamlNode::load_string(text.empty() ? "{}" : text, "--param");
    const world::YamlNode where = world::YamlNode::load_string("{}", "--generator");
    geometry = world::generate_world(o.generator, &params, where);
  } else {
    const world::YamlNode root = world::YamlNode::load_file(o.world_file);
    if (root.is_map() && root.has("image")) {
      grid = world::load_map_server(o.world_file);
    } else {
      geometry = world::parse_world(root);
    }
  }
  if (geometry) {
    const world::RasterizeOptions raster{o.resolution, 0.5, true};
    if (!(o.resolution > 0.0) || !std::isfinite(o.resolution))
      throw world::InputError("--resolution", 0, "", "expected a positive number of metres per cell");
    if (auto problem = world::raster_size_problem(*geometry, raster))
      throw world::InputError(o.world_file.empty() ? "--generator " + o.generator : o.world_file, 0, "", *problem);
    grid = world::rasterize(*geometry, raster);
  }

  // The picture's size, before drawing it: --ppm 10000 on a 100 m map is 10^12 pixels.
  const double picture_px = grid.width() * grid.resolution() * o.pixels_per_metre * grid.height() * grid.resolution() *
                            o.pixels_per_metre;
  if (picture_px > 1e8)
    throw world::InputError("dsmcl world", 0, "--ppm",
                            "expected a picture of at most 10^8 pixels, this map at this scale would be " +
                                std::to_string(static_cast<long long>(picture_px)) + ": lower --ppm");
  // Every output checked before the first is written: a bad --save-map
  // leaves no picture behind.
  world::check_output_file(o.out_png);
  if (!o.save_map.empty()) world::check_output_file(o.save_map);
  if (!o.save_world.empty()) world::check_output_file(o.save_world);
  world::MapCanvas canvas(grid, o.pixels_per_metre);
  if (geometry) canvas.draw_footprints(geometry->footprints());
  canvas.draw_scale_bar();
  world::write_image_atomically(o.out_png, canvas.image());
  if (!o.save_map.empty()) world::save_map_server(grid, o.save_map);
  if (!o.save_world.empty() && geometry) world::save_world(*geometry, o.save_world);
  std::cout << "world: " << grid.width() << " x " << grid.height() << " cells at " << grid.resolution()
            << " m, " << grid.count(world::OccupancyGrid::kFree) << " free; wrote " << o.out_png << "\n";
  return 0;
}

Command world_command() {
  auto o = std::make_shared<WorldCommandOptions>();
  Command c("world", "Draw a world file, a map or a generated world to PNG (bird's-eye)",
            [o] { return run_world_command(*o); });
  c.example("dsmcl world --generator office --out office.png");
  c.option("--world", o->world_file, "World geometry YAML or map_server map YAML");
  c.option("--generator", o->generator, "Generator: office, corridor, symmetric_corridor");
  c.option("--param", o->params, "Generator parameter key=value (repeatable)");
  c.option("--out", o->out_png, "PNG to write").required();
  c.option("--save-map", o->save_map, "Also write the occupancy grid as map_server YAML + PGM");
  c.option("--save-world", o->save_world, "Also write the generated world as world YAML");
  c.option("--resolution", o->resolution, "Grid resolution in metres per cell").show_default();
  c.option("--ppm", o->pixels_per_metre, "Picture scale in pixels per metre").show_default();
  return c;
}

}  // namespace tools
