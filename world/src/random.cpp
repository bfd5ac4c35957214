#include "world/random.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace world {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::uint64_t derive_seed(std::uint64_t seed, const std::string& name) {
  return splitmix64(seed ^ fnv1a(name.data(), name.size()));
}

void Mt19937_64::seed(result_type seed_value) {
  state_[0] = seed_value;
  for (std::size_t i = 1; i < kStateSize; ++i)
    state_[i] = 6364136223846793005ULL * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
  index_ = kStateSize;
}

namespace {
// One word of the twist: the upper bit of `word` and the lower 31 of
// `next`, shifted, the matrix added when odd (a mask, no branch).
inline std::uint64_t twisted(std::uint64_t word, std::uint64_t next, std::uint64_t far) {
  const std::uint64_t x = (word & 0xFFFFFFFF80000000ULL) | (next & 0x7FFFFFFFULL);
  return far ^ (x >> 1) ^ ((0 - (x & 1)) & 0xB5026F5AA96619E9ULL);
}
}  // namespace

void Mt19937_64::twist() {
  constexpr std::size_t n = kStateSize, m = kShift;
  // Each loop reads only words it has not written (i + 1) or words the
  // other loop finished, so its iterations are independent.
  for (std::size_t i = 0; i < n - m; ++i) state_[i] = twisted(state_[i], state_[i + 1], state_[i + m]);
  for (std::size_t i = n - m; i < n - 1; ++i) state_[i] = twisted(state_[i], state_[i + 1], state_[i - (n - m)]);
  state_[n - 1] = twisted(state_[n - 1], state_[0], state_[m - 1]);
  index_ = 0;
}

namespace {

// The top 53 bits as a signed integer: the same value, and its conversion
// to double is one instruction (x86-64 has no unsigned one before AVX-512).
inline std::int64_t top_53_bits(std::uint64_t bits) { return static_cast<std::int64_t>(bits >> 11); }

template <class Engine>
double uniform01_of(Engine& rng) { return static_cast<double>(top_53_bits(rng())) * 0x1.0p-53; }

template <class Engine>
double standard_normal_of(Engine& rng) {
  // Marsaglia's polar method: no cosine, which the laser pays for per beam.
  double u, v, s;
  do {
    u = 2.0 * uniform01_of(rng) - 1.0;
    v = 2.0 * uniform01_of(rng) - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  return u * std::sqrt(-2.0 * std::log(s) / s);
}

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

// What standard_normal_ziggurat_of does once its draw `bits` has missed
// its layer's rectangle (1.5% of draws): the tail or the wedge, then a
// fresh draw and its rectangle. Kept out of line, so the fast path inlines.
template <class Engine>
[[gnu::noinline]] double ziggurat_beyond_rectangle(Engine& rng, const ZigguratTables& t, std::uint64_t bits);

// The first draw's fast path: inside its layer's rectangle.
template <class Engine>
inline double standard_normal_ziggurat_of(Engine& rng, const ZigguratTables& t) {
  const std::uint64_t bits = rng();
  const int layer = static_cast<int>(bits & 0xFF);
  const double z = static_cast<double>(top_53_bits(bits)) * 0x1.0p-53 * t.x[layer];
  if (z < t.x[layer + 1]) {
    // -z when bit 8 is set, by its sign bit: a branch on a random bit
    // mispredicts half the time.
    std::uint64_t z_bits;
    std::memcpy(&z_bits, &z, sizeof z_bits);
    z_bits ^= (bits & 0x100) << 55;
    double signed_z;
    std::memcpy(&signed_z, &z_bits, sizeof signed_z);
    return signed_z;
  }
  return ziggurat_beyond_rectangle(rng, t, bits);
}

template <class Engine>
double ziggurat_beyond_rectangle(Engine& rng, const ZigguratTables& t, std::uint64_t bits) {
  for (;;) {
    const int layer = static_cast<int>(bits & 0xFF);
    const bool negative = (bits & 0x100) != 0;
    const double z = static_cast<double>(top_53_bits(bits)) * 0x1.0p-53 * t.x[layer];
    if (layer == 0) {
      // The tail beyond kR (Marsaglia 1964): exponential proposals, accepted
      // with probability exp(-a^2 / 2); 1 - u keeps log away from 0.
      double a, b;
      do {
        a = -std::log(1.0 - uniform01_of(rng)) / kR;
        b = -std::log(1.0 - uniform01_of(rng));
      } while (b + b < a * a);
      return negative ? -(kR + a) : kR + a;
    }
    // The wedge between x[layer + 1] and x[layer]: under the curve or again.
    const double y = t.f[layer] + uniform01_of(rng) * (t.f[layer + 1] - t.f[layer]);
    if (y < std::exp(-0.5 * z * z)) return negative ? -z : z;
    bits = rng();
    const int next_layer = static_cast<int>(bits & 0xFF);
    const double next_z = static_cast<double>(top_53_bits(bits)) * 0x1.0p-53 * t.x[next_layer];
    if (next_z < t.x[next_layer + 1]) return (bits & 0x100) != 0 ? -next_z : next_z;  // inside the curve
  }
}

template <class Engine>
std::size_t uniform_index_of(Engine& rng, std::size_t count) {
  if (count == 0) throw std::invalid_argument("uniform_index: count must be > 0");
  const auto i = static_cast<std::size_t>(uniform01_of(rng) * static_cast<double>(count));
  return i < count ? i : count - 1;  // a product that rounds up to count
}

}  // namespace

double uniform01(std::mt19937_64& rng) { return uniform01_of(rng); }
double uniform01(Mt19937_64& rng) { return uniform01_of(rng); }
double standard_normal(std::mt19937_64& rng) { return standard_normal_of(rng); }
double standard_normal(Mt19937_64& rng) { return standard_normal_of(rng); }
double standard_normal_ziggurat(std::mt19937_64& rng) { return standard_normal_ziggurat_of(rng, ziggurat_tables()); }
double standard_normal_ziggurat(Mt19937_64& rng) { return standard_normal_ziggurat_of(rng, ziggurat_tables()); }
void standard_normals_ziggurat(Mt19937_64& rng, double* out, std::size_t n) {
  const ZigguratTables& t = ziggurat_tables();
  for (std::size_t i = 0; i < n; ++i) out[i] = standard_normal_ziggurat_of(rng, t);
}
std::size_t uniform_index(std::mt19937_64& rng, std::size_t count) { return uniform_index_of(rng, count); }
std::size_t uniform_index(Mt19937_64& rng, std::size_t count) { return uniform_index_of(rng, count); }

}  // namespace world
