#include "localization/sensor/occluded_beams.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "localization/sensor/laser_beams.h"
#include "world/ray_cast.h"

namespace localization {

std::vector<ClassifiedBeam> classify_beams(const world::RayCaster& caster, const world::LaserScan& scan,
                                           const world::Pose2& robot, int max_beams, double max_range, double margin) {
  const world::RayCaster::Origin sensor = caster.origin_of(robot.transform_point(scan.sensor_pose.translation()));
  std::vector<ClassifiedBeam> out;
  for (const LaserBeam& b : select_beams(scan, max_beams, max_range, false)) {
    // world::cast_ray's direction, so its range to the last bit.
    const double angle = robot.theta + b.angle;
    const world::RayCaster::Direction d(std::cos(angle), std::sin(angle));
    const double mapped = caster.cast(sensor, d, max_range).value_or(max_range);
    ClassifiedBeam c;
    c.index = b.index;
    if (b.range < mapped - margin)
      c.fit = BeamFit::kShort;
    else if (b.range > mapped + margin)
      c.fit = BeamFit::kLong;
    out.push_back(c);
  }
  return out;
}

std::vector<ClassifiedBeam> classify_beams(const world::OccupancyGrid& grid, const world::DistanceField* clearance,
                                           const world::LaserScan& scan, const world::Pose2& robot, int max_beams,
                                           double max_range, double margin) {
  return classify_beams(world::RayCaster(grid, clearance), scan, robot, max_beams, max_range, margin);
}

world::LaserScan keep_only(const world::LaserScan& scan, const std::vector<ClassifiedBeam>& beams, BeamFit fit) {
  world::LaserScan kept = scan;
  std::fill(kept.ranges.begin(), kept.ranges.end(), std::numeric_limits<float>::quiet_NaN());
  for (const ClassifiedBeam& b : beams)
    if (b.fit == fit) kept.ranges[b.index] = scan.ranges[b.index];
  return kept;
}

std::size_t count_fit(const std::vector<ClassifiedBeam>& beams, BeamFit fit) {
  std::size_t n = 0;
  for (const ClassifiedBeam& b : beams) n += b.fit == fit;
  return n;
}

}  // namespace localization
