#include "ray_cast_simd.h"

#ifdef DSMCL_RAY_CAST_SIMD

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace world::ray_cast_simd {

namespace {

// cast_block in AVX-512, chosen at run time (the build stays x86-64
// baseline): eight rays per vector, each step computing both the jump and
// the cell step and keeping the one its lane takes, so no branch depends on
// the map. With -ffp-contract=off these are the scalar Ray's operations in
// vector form (IEEE add, mul, floor), so every range has the same bits.
// GCC takes the target for the whole block; clang wants it on each function
// (lambdas included), which its attribute pragma does.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f,avx512vl,avx512dq"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq")
// GCC 12's own _mm512_undefined_pd trips this (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

// A Ray's state, eight lanes; `ray` indexes origins and out.
struct RayLanes {
  __m512d t, t_max_c, t_max_r, px, py;
  __m256i col, row, ray;
  __mmask8 live = 0;
};

// One Direction and grid, broadcast; dx_sign and dy_sign are the same for
// every lane, so boundaries() branches on them predictably.
struct LaneConstants {
  __m512d dx, dy, t_delta_c, t_delta_r, t_limit, inverse_res, res;
  __m256i step_c, step_r, width, height;
  int dx_sign, dy_sign;
};

// Ray::boundaries along one axis: the parameter of the next boundary
// crossed from `pos` in cell `cell` (as double) at parameter t.
inline __m512d next_boundary(int sign, __m512d t, __m512d cell, __m512d pos, __m512d t_delta) {
  if (sign > 0) return _mm512_add_pd(t, _mm512_mul_pd(_mm512_sub_pd(_mm512_add_pd(cell, _mm512_set1_pd(1.0)), pos), t_delta));
  if (sign < 0) return _mm512_add_pd(t, _mm512_mul_pd(_mm512_sub_pd(pos, cell), t_delta));
  return t_delta;
}

// The block's rays as Ray::start leaves them, by field, padded by 8 so a
// vector load from any index up to n stays inside. In buffers kept per
// thread: no allocation per block.
struct StartColumns {
  double *px, *py, *t_max_c, *t_max_r;
  int *col, *row;
  StartColumns(const RayCaster::Origin* origins, std::size_t n, const LaneConstants& k) {
    static thread_local std::vector<double> doubles;
    static thread_local std::vector<int> ints;
    const std::size_t padded = n + 8;
    if (doubles.size() < 4 * padded) doubles.resize(4 * padded);
    if (ints.size() < 2 * padded) ints.resize(2 * padded);
    px = doubles.data();
    py = px + padded;
    t_max_c = py + padded;
    t_max_r = t_max_c + padded;
    col = ints.data();
    row = col + padded;
    for (std::size_t i = 0; i < n; ++i) {
      px[i] = origins[i].px;
      py[i] = origins[i].py;
      col[i] = origins[i].col;
      row[i] = origins[i].row;
    }
    const __m512d zero = _mm512_setzero_pd();
    for (std::size_t i = 0; i < n; i += 8) {
      const __m512d x = _mm512_add_pd(_mm512_loadu_pd(&px[i]), _mm512_mul_pd(zero, k.dx));
      const __m512d y = _mm512_add_pd(_mm512_loadu_pd(&py[i]), _mm512_mul_pd(zero, k.dy));
      const __m512d c = _mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(&col[i])));
      const __m512d r = _mm512_cvtepi32_pd(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(&row[i])));
      _mm512_storeu_pd(&t_max_c[i], next_boundary(k.dx_sign, zero, c, x, k.t_delta_c));
      _mm512_storeu_pd(&t_max_r[i], next_boundary(k.dy_sign, zero, r, y, k.t_delta_r));
    }
  }
};

// Starts rays next, next + 1, ... in the lanes of `ended`, as long as there
// are rays left; the other ended lanes go dead.
inline void refill(RayLanes& r, __mmask8 ended, const StartColumns& s, int n, int& next) {
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  r.ray = _mm256_mask_expand_epi32(r.ray, ended, _mm256_add_epi32(_mm256_set1_epi32(next), iota));
  const std::size_t first = static_cast<std::size_t>(std::min(next, n));
  next += __builtin_popcount(ended);
  const __mmask8 fresh = _mm256_mask_cmplt_epi32_mask(ended, r.ray, _mm256_set1_epi32(n));
  r.live = (r.live & ~ended) | fresh;
  // Expanding puts the first popcount(fresh) loaded values into those lanes, in order.
  r.px = _mm512_mask_expand_pd(r.px, fresh, _mm512_loadu_pd(&s.px[first]));
  r.py = _mm512_mask_expand_pd(r.py, fresh, _mm512_loadu_pd(&s.py[first]));
  r.t_max_c = _mm512_mask_expand_pd(r.t_max_c, fresh, _mm512_loadu_pd(&s.t_max_c[first]));
  r.t_max_r = _mm512_mask_expand_pd(r.t_max_r, fresh, _mm512_loadu_pd(&s.t_max_r[first]));
  r.col = _mm256_mask_expand_epi32(r.col, fresh, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&s.col[first])));
  r.row = _mm256_mask_expand_epi32(r.row, fresh, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(&s.row[first])));
  r.t = _mm512_mask_mov_pd(r.t, fresh, _mm512_setzero_pd());
}

// Ray::step in every live lane. Returns the lanes whose ray ended; `hit`:
// those that ended in an occupied cell (the others left the grid or passed
// the limit).
inline __mmask8 step(RayLanes& r, const LaneConstants& k, const float* cells, __mmask8& hit) {
  const __mmask8 running = _mm512_mask_cmp_pd_mask(r.live, r.t, k.t_limit, _CMP_LE_OQ);
  // Unsigned compares: a negative index wraps to a large one.
  const __mmask8 inside =
      _mm256_mask_cmplt_epu32_mask(_mm256_mask_cmplt_epu32_mask(running, r.col, k.width), r.row, k.height);
  const __m256i index = _mm256_add_epi32(_mm256_mullo_epi32(r.row, k.width), r.col);
  const __m256 v = _mm256_mmask_i32gather_ps(_mm256_setzero_ps(), inside, index, cells, 4);
  hit = _mm256_mask_cmp_ps_mask(inside, v, _mm256_setzero_ps(), _CMP_LT_OQ);
  const __mmask8 open = inside & ~hit;
  const __m512d cells_clear = _mm512_mul_pd(_mm512_cvtps_pd(v), k.inverse_res);
  const __mmask8 jump = _mm512_mask_cmp_pd_mask(open, cells_clear, _mm512_set1_pd(3.0), _CMP_GE_OQ);
  const __mmask8 walk = open & ~jump;
  const __mmask8 along_c = _mm512_mask_cmp_pd_mask(walk, r.t_max_c, r.t_max_r, _CMP_LT_OQ);
  const __mmask8 along_r = walk & ~along_c;

  // The jump, from the old t.
  const __m512d t_jump = _mm512_add_pd(r.t, _mm512_sub_pd(cells_clear, _mm512_set1_pd(1.5)));
  const __m512d x = _mm512_add_pd(r.px, _mm512_mul_pd(t_jump, k.dx)), y = _mm512_add_pd(r.py, _mm512_mul_pd(t_jump, k.dy));
  const __m512d col_jump = _mm512_roundscale_pd(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m512d row_jump = _mm512_roundscale_pd(y, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);

  // min(a, b) is `a < b ? a : b`, as the scalar step's choice.
  r.t = _mm512_mask_mov_pd(_mm512_mask_min_pd(r.t, walk, r.t_max_c, r.t_max_r), jump, t_jump);
  r.t_max_c = _mm512_mask_mov_pd(_mm512_mask_add_pd(r.t_max_c, along_c, r.t_max_c, k.t_delta_c), jump,
                                 next_boundary(k.dx_sign, t_jump, col_jump, x, k.t_delta_c));
  r.t_max_r = _mm512_mask_mov_pd(_mm512_mask_add_pd(r.t_max_r, along_r, r.t_max_r, k.t_delta_r), jump,
                                 next_boundary(k.dy_sign, t_jump, row_jump, y, k.t_delta_r));
  r.col = _mm256_mask_mov_epi32(_mm256_mask_add_epi32(r.col, along_c, r.col, k.step_c), jump, _mm512_cvttpd_epi32(col_jump));
  r.row = _mm256_mask_mov_epi32(_mm256_mask_add_epi32(r.row, along_r, r.row, k.step_r), jump, _mm512_cvttpd_epi32(row_jump));
  return r.live & ~open;
}

}  // namespace

void cast_block_avx512(const float* cells, int w, int h, double res, double inverse_res, const RayCaster::Origin* origins,
                       std::size_t n, const RayCaster::Direction& d, double t_limit, std::optional<double>* out) {
  if (n == 0) return;
  LaneConstants k;
  k.dx = _mm512_set1_pd(d.dx);
  k.dy = _mm512_set1_pd(d.dy);
  k.t_delta_c = _mm512_set1_pd(d.t_delta_c);
  k.t_delta_r = _mm512_set1_pd(d.t_delta_r);
  k.t_limit = _mm512_set1_pd(t_limit);
  k.inverse_res = _mm512_set1_pd(inverse_res);
  k.res = _mm512_set1_pd(res);
  k.step_c = _mm256_set1_epi32(d.step_c);
  k.step_r = _mm256_set1_epi32(d.step_r);
  k.width = _mm256_set1_epi32(w);
  k.height = _mm256_set1_epi32(h);
  k.dx_sign = d.dx > 0 ? 1 : (d.dx < 0 ? -1 : 0);
  k.dy_sign = d.dy > 0 ? 1 : (d.dy < 0 ? -1 : 0);
  const StartColumns start(origins, n, k);

  // Ended rays are logged (range, or NaN for none; ray index) and written
  // to `out` in batches: no branch per ray.
  constexpr int kLog = 64;
  alignas(64) double logged_range[kLog + 8];
  alignas(32) int logged_ray[kLog + 8];
  int logged = 0;
  auto flush = [&] {
    for (int j = 0; j < logged; ++j)
      out[logged_ray[j]] = std::isnan(logged_range[j]) ? std::nullopt : std::optional<double>(logged_range[j]);
    logged = 0;
  };

  constexpr int kGroups = 2;  // independent vectors: one's gather latency overlaps the other's work
  RayLanes lanes[kGroups];
  int next = 0;
  const __m512d none = _mm512_set1_pd(std::numeric_limits<double>::quiet_NaN());
  for (RayLanes& r : lanes) {
    r.t = r.t_max_c = r.t_max_r = r.px = r.py = _mm512_setzero_pd();
    r.col = r.row = r.ray = _mm256_setzero_si256();
    refill(r, 0xff, start, static_cast<int>(n), next);
  }
  for (;;) {
    __mmask8 any_live = 0;
#pragma GCC unroll 4
    for (RayLanes& r : lanes) {
      __mmask8 hit;
      // No branch on `ended`: most steps end a ray in some lane, unpredictably.
      const __mmask8 ended = step(r, k, cells, hit);
      const __m512d range = _mm512_mask_mul_pd(none, hit, r.t, k.res);
      _mm512_storeu_pd(logged_range + logged, _mm512_maskz_compress_pd(ended, range));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(logged_ray + logged), _mm256_maskz_compress_epi32(ended, r.ray));
      logged += __builtin_popcount(ended);
      refill(r, ended, start, static_cast<int>(n), next);
      any_live |= r.live;
    }
    if (logged > kLog - 8 * kGroups) flush();
    if (!any_live) break;
  }
  flush();
}

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif

}  // namespace world::ray_cast_simd

#endif
