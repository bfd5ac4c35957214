#pragma once
// RayCaster::cast_block's vector kernels (ray_cast_avx512.cpp,
// ray_cast_avx2.cpp), chosen at run time by RayCaster: the build stays
// x86-64 baseline. Each runs the scalar traversal's IEEE operations in
// vector lanes (-ffp-contract=off, no FMA), so every range has the same
// bits as RayCaster::cast's.

#include <cstddef>
#include <optional>

#include "world/ray_cast.h"

#if defined(__x86_64__) && defined(__GNUC__)
#define DSMCL_RAY_CAST_SIMD 1

namespace world::ray_cast_simd {

// cast_block's contract for n rays through `cells` (RayCaster's merged
// grid and clearance), t_limit in cells; indices must fit 32-bit lanes.
void cast_block_avx512(const float* cells, int w, int h, double res, double inverse_res,
                       const RayCaster::Origin* origins, std::size_t n, const RayCaster::Direction& d,
                       double t_limit, std::optional<double>* out);
void cast_block_avx2(const float* cells, int w, int h, double res, double inverse_res,
                     const RayCaster::Origin* origins, std::size_t n, const RayCaster::Direction& d, double t_limit,
                     std::optional<double>* out);

}  // namespace world::ray_cast_simd

#endif
