#pragma once
// Sensor resetting (Lenser and Veloso 2000; DetectionResetting in
// detection_model.h): a detection the belief cannot explain hands `share`
// of the weight, and as many of the lightest particles, to poses drawn from
// the detection's Gaussian (on free space) with uniform headings.

#include <cstddef>

#include "localization/sensor/detection_model.h"
#include "world/occupancy_grid.h"
#include "world/pose2.h"
#include "world/random.h"

namespace localization {

class Belief;

class SensorResetting {
 public:
  // Replaces the lightest particles (ties by index) by draws from
  // `detection`, at the capture stamp and moved to the particles' frame by
  // the inverse of `motion` (the odometry from the last update to the stamp).
  // Draws from `rng`: per drawn particle, up to 16 pairs of normals until a
  // free point, then a heading. Nothing with fewer than 2 particles.
  void reset(Belief& belief, world::Mt19937_64& rng, const world::OccupancyGrid& map,
             const DetectionObservation& detection, double share, const world::Pose2& motion);
  std::size_t count() const { return count_; }

 private:
  std::size_t count_ = 0;
};

}  // namespace localization
