#pragma once
// A zig-zag that covers a camera's view of the floor, for the calibration
// drive: straight sweep lines `spacing` apart inside the region (shrunk by
// `margin` so the whole marker stays in view) and on ground the robot can
// reach, in several passes that cross each other, joined by collision-free
// segments.

#include <Eigen/Core>
#include <vector>

#include "cameras/visibility.h"
#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace sim {

struct CoverageParams {
  double spacing = 0.4;     // metres between neighbouring sweep lines of one pass
  double margin = 0.3;      // metres kept inside the region's edges (marker radius plus a bit)
  int passes = 2;           // pass k runs along the principal direction (k even) or across it (k odd);
                            // passes 2 and 3 are offset by spacing / 2, and so on alternately
  double clearance = 0.35;  // metres from the nearest occupied cell centre (planning_clearance of the default robot)
  double min_line_length = 0.2;  // metres: shorter pieces of a sweep line are dropped
  // Metres: more passes (up to 8) are added while the sweep lines total less;
  // 200 pairs 0.2 m apart need 40 m plus what the turns lose.
  double min_sweep_length = 0.0;
};

struct SweepLine {
  Eigen::Vector2d start, end;  // world frame, metres, in driving order
  int pass = 0;
};

struct CoverageRoute {
  std::vector<Eigen::Vector2d> waypoints;  // the whole drive: sweep lines and the joins between them
  std::vector<SweepLine> lines;            // the sweep lines, in driving order
  double sweep_length = 0.0;               // metres, of the lines alone
  Eigen::Vector2d principal_direction = Eigen::Vector2d::UnitX();  // unit; pass 0's lines run along it
};

// Only the largest 4-connected piece of (region shrunk by margin) intersected
// with the passable cells of `map` is swept (a view may fall apart into
// pieces behind furniture or through doors). Lines run along the piece's
// principal axis (the longest extent of its cells), each clipped to its
// longest run inside the piece; alternate lines run back. Each pass starts at
// the end nearest to where the previous one stopped. A join that is not a
// straight passable segment is planned (plan_path); a line that cannot be
// reached that way is dropped. Empty when nothing of the region is passable.
// `field` is a DistanceField of `map` with max_distance >= params.clearance.
CoverageRoute coverage_zigzag(const cameras::FloorRegion& region, const world::OccupancyGrid& map,
                              const world::DistanceField& field, const CoverageParams& params = {});

}  // namespace sim
