#pragma once
// What this CPU runs beyond the x86-64 baseline the build targets, for the
// kernels that choose their instructions at run time (world/portable_math.h,
// world::RayCaster::cast_block, the likelihood field). Asked once, cached.

namespace world {

bool cpu_has_avx2();
// AVX-512 F, VL and DQ: what the kernels use.
bool cpu_has_avx512();

}  // namespace world
