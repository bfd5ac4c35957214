#pragma once
// Per-component random engines (DESIGN.md "Randomness"): each noise source
// draws from its own std::mt19937_64 seeded from (scenario seed, component
// name), so adding a sensor never shifts another sensor's noise.
//
// The samplers below are written out instead of using <random>'s
// distributions: those are implementation-defined, these give the same
// numbers with any standard library (mt19937_64's output is fixed by the
// standard), which keeps the golden-hash test portable.

#include <cstdint>
#include <random>
#include <string>

namespace sim {

// A well-mixed 64-bit seed from the scenario seed and a component name
// ("laser", "odometry", "camera:east", ...): FNV-1a of the name, then
// splitmix64 of (seed xor hash).
std::uint64_t derive_seed(std::uint64_t scenario_seed, const std::string& component_name);

// Uniform in [0, 1) with 53 random bits.
double uniform01(std::mt19937_64& rng);

// Standard normal N(0, 1) by Marsaglia's polar method (one value per call).
double standard_normal(std::mt19937_64& rng);

// 64-bit FNV-1a over raw bytes, continuing from `hash` (for golden hashes).
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnvOffsetBasis);

}  // namespace sim
