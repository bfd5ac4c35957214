#include "world/random.h"

#include <cmath>
#include <cstdint>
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

namespace {

// Layer i (0..255) of the ziggurat covers x in [0, x[i]) and y between
// f[i] = exp(-x[i]^2 / 2) and f[i + 1]; every layer has the area kArea.
// Layer 0 is the base strip, wide enough that its part beyond kR stands for
// the tail. Constants for 256 layers from Marsaglia and Tsang (2000).
constexpr int kLayers = 256;
constexpr double kR = 3.6541528853610088;     // where the tail starts
constexpr double kArea = 4.92867323399e-3;    // of each layer (density exp(-x^2/2))

struct ZigguratTables {
  double x[kLayers + 1];
  double f[kLayers + 1];
  ZigguratTables() {
    auto density = [](double v) { return std::exp(-0.5 * v * v); };
    x[0] = kArea / density(kR);
    x[1] = kR;
    for (int i = 1; i < kLayers - 1; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(kArea / x[i] + density(x[i])));
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = density(x[i]);
  }
};

const ZigguratTables& ziggurat_tables() {
  static const ZigguratTables tables;
  return tables;
}

}  // namespace

double standard_normal_ziggurat(std::mt19937_64& rng) {
  const ZigguratTables& t = ziggurat_tables();
  for (;;) {
    const std::uint64_t bits = rng();
    const int layer = static_cast<int>(bits & 0xFF);
    const bool negative = (bits & 0x100) != 0;
    const double z = static_cast<double>(bits >> 11) * 0x1.0p-53 * t.x[layer];
    if (z < t.x[layer + 1]) return negative ? -z : z;  // inside the curve
    if (layer == 0) {
      // The tail beyond kR (Marsaglia 1964): exponential proposals, accepted
      // with probability exp(-a^2 / 2); 1 - u keeps log away from 0.
      double a, b;
      do {
        a = -std::log(1.0 - uniform01(rng)) / kR;
        b = -std::log(1.0 - uniform01(rng));
      } while (b + b < a * a);
      return negative ? -(kR + a) : kR + a;
    }
    // The wedge between x[layer + 1] and x[layer]: under the curve or again.
    const double y = t.f[layer] + uniform01(rng) * (t.f[layer + 1] - t.f[layer]);
    if (y < std::exp(-0.5 * z * z)) return negative ? -z : z;
  }
}

std::size_t uniform_index(std::mt19937_64& rng, std::size_t count) {
  if (count == 0) throw std::invalid_argument("uniform_index: count must be > 0");
  const auto i = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(count));
  return i < count ? i : count - 1;  // a product that rounds up to count
}

}  // namespace world
