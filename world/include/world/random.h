#pragma once
// Samplers written out instead of <random>'s distributions: those are
// implementation-defined, these give the same numbers with any standard
// library (std::mt19937_64's output is fixed by the standard; the normal's
// std::log and std::sqrt are correctly rounded in glibc, and other C
// libraries may differ in the last bit of log), so a seed means the same run
// everywhere. Every library draws through these.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>

namespace world {

// splitmix64's output function (Steele, Lea, Flood 2014): a bijection of
// 64-bit words that sends neighbouring inputs to unrelated outputs. The one
// mixer every seed derivation goes through (splitmix64(0) is
// 0xE220A8397B1DCDAF, the first output of the reference generator).
std::uint64_t splitmix64(std::uint64_t x);

// 64-bit FNV-1a over raw bytes, continuing from `hash` (names, golden hashes).
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnvOffsetBasis);

// A well-mixed 64-bit seed from a run's seed and a component name ("laser",
// "odometry", "camera:east", ...): splitmix64(seed xor FNV-1a(name)). Each
// noise source seeds its own engine from it (DESIGN.md "Randomness"), so
// adding a sensor never shifts another sensor's noise.
std::uint64_t derive_seed(std::uint64_t seed, const std::string& name);

// std::mt19937_64, the same numbers for the same seed (the standard fixes
// them), about three times faster: its twist is written as two loops
// without a carried dependence or a branch, which GCC vectorizes (2.0 ns a
// number against 6.6 on this project's machine). The filter's hot loops
// draw from it; the other components keep std::mt19937_64.
class Mt19937_64 {
 public:
  using result_type = std::uint64_t;
  static constexpr std::size_t kStateSize = 312, kShift = 156;
  explicit Mt19937_64(result_type seed_value = 5489u) { seed(seed_value); }
  void seed(result_type seed_value);
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }
  result_type operator()() {
    if (index_ >= kStateSize) twist();
    result_type y = state_[index_++];
    y ^= (y >> 29) & 0x5555555555555555ULL;
    y ^= (y << 17) & 0x71D67FFFEDA60000ULL;
    y ^= (y << 37) & 0xFFF7EEE000000000ULL;
    return y ^ (y >> 43);
  }

 private:
  void twist();
  alignas(64) result_type state_[kStateSize];
  std::size_t index_ = kStateSize;
};

// Uniform in [0, 1) with 53 random bits.
double uniform01(std::mt19937_64& rng);
double uniform01(Mt19937_64& rng);

// Standard normal N(0, 1) by Marsaglia's polar method (one value per call).
double standard_normal(std::mt19937_64& rng);
double standard_normal(Mt19937_64& rng);

// Standard normal N(0, 1) by the ziggurat method with 256 layers (Marsaglia
// and Tsang 2000, with Doornik's 2005 fix: the layer index and the uniform
// come from disjoint bits of one 64-bit draw). 98.5% of calls take one draw,
// a multiply and a compare; the polar method takes 2.5 draws, a log, a sqrt
// and a division (BM_NormalZiggurat, BM_NormalPolar). The tables are
// computed once with std::exp and std::log (correctly rounded in glibc, as
// above). The filter's motion model draws from it (a 2000-particle update
// 40% cheaper than with the polar method; localization/README.md, issue 17's
// fourth pass, has what the switch did to every run's realisation).
double standard_normal_ziggurat(std::mt19937_64& rng);
double standard_normal_ziggurat(Mt19937_64& rng);
// n of them into out: the numbers of n calls, without a call each.
void standard_normals_ziggurat(Mt19937_64& rng, double* out, std::size_t n);

// Uniform integer in [0, count); count 0 throws std::invalid_argument
// (count < 2^53: the bias is below 2^-53 x count).
std::size_t uniform_index(std::mt19937_64& rng, std::size_t count);
std::size_t uniform_index(Mt19937_64& rng, std::size_t count);

}  // namespace world
