#pragma once
// World generators for scenarios, tests and benchmarks. Each is
// deterministic in its parameters. Invalid parameters throw
// std::invalid_argument naming the parameter.

#include "world/geometry.h"

namespace world {

// An office floor: a corridor along x with rooms above and below, each with a
// door onto the corridor and furniture. Deliberately asymmetric (room widths,
// door offsets, furniture differ), so laser-only global localization can
// succeed. The floor spans [0, width] x [0, depth].
struct OfficeParams {
  double width = 20.0;           // metres, along the corridor
  double depth = 12.0;           // metres
  double corridor_width = 2.0;   // metres
  int rooms_above = 3;           // rooms north of the corridor
  int rooms_below = 4;           // rooms south of the corridor
  double door_width = 0.9;       // metres
  double wall_thickness = 0.1;   // metres
  double wall_height = 2.5;      // metres
  bool furniture = true;
};
WorldGeometry make_office(const OfficeParams& params = {});

// A closed straight corridor centred on the origin along x.
struct CorridorParams {
  double length = 20.0;  // metres
  double width = 2.0;    // metres
  double wall_thickness = 0.1;
  double wall_height = 2.5;
};
WorldGeometry make_corridor(const CorridorParams& params = {});

// A corridor with rooms on both sides, identical under a 180 degree rotation
// about the origin: a laser cannot tell (x, y, theta) from (-x, -y, theta+pi).
struct SymmetricParams {
  double length = 20.0;          // metres, along x, centred on 0
  double corridor_width = 2.0;   // metres
  double room_depth = 4.0;       // metres, on each side of the corridor
  int rooms_per_side = 3;
  double door_width = 0.9;
  double wall_thickness = 0.1;
  double wall_height = 2.5;
  bool furniture = true;
};
WorldGeometry make_symmetric_corridor(const SymmetricParams& params = {});

// The world rotated by `radians` about the origin (used to check symmetry).
WorldGeometry rotated(const WorldGeometry& world, double radians);

}  // namespace world
