#pragma once
// Per-component random engines (DESIGN.md "Randomness"): each noise source
// draws from its own std::mt19937_64 seeded from (scenario seed, component
// name), so adding a sensor never shifts another sensor's noise.
// The samplers and the seed derivation are world's (world/random.h), written
// out so that the golden-hash test is portable across standard libraries.

#include <cstdint>
#include <random>
#include <string>

#include "world/random.h"

namespace sim {

using world::standard_normal;
using world::uniform01;

// world::derive_seed: FNV-1a of the component name, then splitmix64 of
// (scenario seed xor hash).
using world::derive_seed;

// world::fnv1a: 64-bit FNV-1a over raw bytes (for golden hashes).
using world::fnv1a;
using world::kFnvOffsetBasis;

}  // namespace sim
