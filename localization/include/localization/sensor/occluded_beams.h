#pragma once
// How the map explains each beam of a scan seen from one pose, by a ray cast
// along it: as mapped (the reading is within `margin` of the map's range),
// short (it ends more than `margin` before the map's first obstacle:
// something the map lacks stands in front, a person, a chair) or long (it
// passes where the map has an obstacle: a wrong pose, or a door the map has
// closed). A crowd passing the laser makes short beams only; a wrong pose
// makes short and long ones alike. Leaving the short beams out of what
// augmented MCL averages is how the filter tells a crowd from a kidnapping
// (localization/README.md "A crowd is not a kidnapping").

#include <cstddef>
#include <vector>

#include "world/distance_field.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"
#include "world/pose2.h"
#include "world/ray_cast.h"

namespace localization {

enum class BeamFit { kAsMapped, kShort, kLong };

struct ClassifiedBeam {
  std::size_t index = 0;  // the reading's index in the scan
  BeamFit fit = BeamFit::kAsMapped;
};

// The beams select_beams(scan, max_beams, max_range, false) picks (no
// max-range readings: a missing return says nothing about its length), each
// compared with the map's range from the sensor on `robot` (world frame; the
// scan's sensor_pose on it), max_range where the ray meets nothing within
// it. `clearance`, a DistanceField of `grid`, only speeds the casts (see
// world::cast_ray).
std::vector<ClassifiedBeam> classify_beams(const world::OccupancyGrid& grid, const world::DistanceField* clearance,
                                           const world::LaserScan& scan, const world::Pose2& robot, int max_beams,
                                           double max_range, double margin);
// The same with a caster built once (the filter classifies at every scan):
// the same ranges, so the same classes.
std::vector<ClassifiedBeam> classify_beams(const world::RayCaster& caster, const world::LaserScan& scan,
                                           const world::Pose2& robot, int max_beams, double max_range, double margin);

// A copy of `scan` whose readings other than the `fit` ones of `beams` are
// NaN, so that a laser model given it weighs exactly those beams.
world::LaserScan keep_only(const world::LaserScan& scan, const std::vector<ClassifiedBeam>& beams, BeamFit fit);

// How many of `beams` are `fit`.
std::size_t count_fit(const std::vector<ClassifiedBeam>& beams, BeamFit fit);

}  // namespace localization
