#pragma once
// The laser's noise mixture (the paper's Fig. 1; Probabilistic Robotics 6.3,
// the four-part beam model), sampled: given the true range along a beam,
// draw what the laser reads.

#include "sim/config.h"
#include "world/random.h"

namespace sim {

class LaserNoiseModel {
 public:
  // Which part of the mixture a reading came from.
  enum class Component { kHit, kShort, kMax, kRandom };

  LaserNoiseModel(const LaserNoiseConfig& config, double range_max);

  // true_range: metres to the first surface, or >= range_max when the beam
  // hits nothing. Returns metres in [0, range_max]:
  // - hit: N(true_range, hit_sigma^2) redrawn until in [0, range_max) (the
  //   truncation of Table 6.1); a beam that hits nothing reads range_max;
  // - short: exponential with rate short_lambda, truncated to [0, true_range];
  // - max: exactly range_max;
  // - random: uniform in [0, range_max).
  // (world::Mt19937_64: std::mt19937_64's numbers, drawn faster; the laser
  // takes one to three per beam.)
  double sample(double true_range, world::Mt19937_64& rng, Component* component = nullptr) const;

 private:
  LaserNoiseConfig config_;
  double range_max_;
};

}  // namespace sim
