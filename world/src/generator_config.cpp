#include "world/generator_config.h"

#include <stdexcept>

#include "world/generators.h"

namespace world {
namespace {

void read(const YamlNode* p, const char* key, double& v) {
  if (p && p->has(key)) v = (*p)[key].as_double();
}
void read(const YamlNode* p, const char* key, int& v) {
  if (p && p->has(key)) v = (*p)[key].as_int();
}
void read(const YamlNode* p, const char* key, bool& v) {
  if (p && p->has(key)) v = (*p)[key].as_bool();
}

template <class F>
WorldGeometry checked(const YamlNode* params, const YamlNode& where, F make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    (params ? *params : where).fail(e.what());
  }
}

}  // namespace

std::vector<std::string> generator_names() { return {"office", "corridor", "symmetric_corridor"}; }

WorldGeometry generate_world(const std::string& name, const YamlNode* p, const YamlNode& where) {
  if (p) p->expect_map();
  if (name == "office") {
    if (p) p->allow_only({"width", "depth", "corridor_width", "rooms_above", "rooms_below", "door_width",
                          "wall_thickness", "wall_height", "furniture"});
    OfficeParams o;
    read(p, "width", o.width), read(p, "depth", o.depth), read(p, "corridor_width", o.corridor_width);
    read(p, "rooms_above", o.rooms_above), read(p, "rooms_below", o.rooms_below), read(p, "door_width", o.door_width);
    read(p, "wall_thickness", o.wall_thickness), read(p, "wall_height", o.wall_height), read(p, "furniture", o.furniture);
    return checked(p, where, [&] { return make_office(o); });
  }
  if (name == "corridor") {
    if (p) p->allow_only({"length", "width", "wall_thickness", "wall_height"});
    CorridorParams o;
    read(p, "length", o.length), read(p, "width", o.width);
    read(p, "wall_thickness", o.wall_thickness), read(p, "wall_height", o.wall_height);
    return checked(p, where, [&] { return make_corridor(o); });
  }
  if (name == "symmetric_corridor") {
    if (p) p->allow_only({"length", "corridor_width", "room_depth", "rooms_per_side", "door_width", "wall_thickness",
                          "wall_height", "furniture"});
    SymmetricParams o;
    read(p, "length", o.length), read(p, "corridor_width", o.corridor_width), read(p, "room_depth", o.room_depth);
    read(p, "rooms_per_side", o.rooms_per_side), read(p, "door_width", o.door_width);
    read(p, "wall_thickness", o.wall_thickness), read(p, "wall_height", o.wall_height), read(p, "furniture", o.furniture);
    return checked(p, where, [&] { return make_symmetric_corridor(o); });
  }
  std::string list;
  for (const auto& n : generator_names()) list += (list.empty() ? "" : ", ") + n;
  where.fail("unknown generator '" + name + "' (expected one of: " + list + ")");
}

}  // namespace world
