#include "sim/laser_noise.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sim/seeding.h"

namespace sim {

LaserNoiseModel::LaserNoiseModel(const LaserNoiseConfig& config, double range_max)
    : config_(config), range_max_(range_max) {
  assert(range_max > 0.0);
  assert(config.short_probability + config.max_probability + config.random_probability <= 1.0 + 1e-12);
}

double LaserNoiseModel::sample(double true_range, world::Mt19937_64& rng, Component* component) const {
  const bool no_return = true_range >= range_max_;
  const double z_true = std::min(true_range, range_max_);
  const double pick = uniform01(rng);
  const double short_end = config_.short_probability;
  const double max_end = short_end + config_.max_probability;
  const double random_end = max_end + config_.random_probability;
  auto report = [&](Component c) {
    if (component != nullptr) *component = c;
  };
  if (pick < short_end) {
    report(Component::kShort);
    // Inverse CDF of the exponential truncated to [0, z_true].
    const double mass = 1.0 - std::exp(-config_.short_lambda * z_true);
    return -std::log(1.0 - uniform01(rng) * mass) / config_.short_lambda;
  }
  if (pick < max_end) {
    report(Component::kMax);
    return range_max_;
  }
  if (pick < random_end) {
    report(Component::kRandom);
    return uniform01(rng) * range_max_;
  }
  report(Component::kHit);
  if (no_return || config_.hit_sigma == 0.0) return z_true;
  // Redraw outside [0, range_max): truncated normal. A true range near the
  // limits with a large sigma would loop long, so give up after 32 tries.
  for (int attempt = 0; attempt < 32; ++attempt) {
    const double z = z_true + config_.hit_sigma * standard_normal(rng);
    if (z >= 0.0 && z < range_max_) return z;
  }
  return z_true;
}

}  // namespace sim
