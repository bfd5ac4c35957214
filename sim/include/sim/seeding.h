#pragma once
// Per-component random engines (DESIGN.md "Randomness"): each noise source
// draws from its own std::mt19937_64 seeded from (scenario seed, component
// name), so adding a sensor never shifts another sensor's noise.
// The samplers are world's (world/random.h), written out so that the
// golden-hash test is portable across standard libraries.

#include <cstdint>
#include <random>
#include <string>

#include "world/random.h"

namespace sim {

using world::standard_normal;
using world::uniform01;

// A well-mixed 64-bit seed from the scenario seed and a component name
// ("laser", "odometry", "camera:east", ...): FNV-1a of the name, then
// splitmix64 of (seed xor hash).
std::uint64_t derive_seed(std::uint64_t scenario_seed, const std::string& component_name);

// 64-bit FNV-1a over raw bytes, continuing from `hash` (for golden hashes).
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = kFnvOffsetBasis);

}  // namespace sim
