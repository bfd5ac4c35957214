#include "world/random.h"

#include <cmath>
#include <stdexcept>

namespace world {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double standard_normal(std::mt19937_64& rng) {
  // Marsaglia's polar method: no cosine, which the laser pays for per beam.
  double u, v, s;
  do {
    u = 2.0 * uniform01(rng) - 1.0;
    v = 2.0 * uniform01(rng) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

std::size_t uniform_index(std::mt19937_64& rng, std::size_t count) {
  if (count == 0) throw std::invalid_argument("uniform_index: count must be > 0");
  const auto i = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(count));
  return i < count ? i : count - 1;  // a product that rounds up to count
}

}  // namespace world
