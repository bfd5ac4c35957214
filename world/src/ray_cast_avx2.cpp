#include "ray_cast_simd.h"

#ifdef DSMCL_RAY_CAST_SIMD

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace world::ray_cast_simd {

// cast_block in AVX2 (no FMA: the same IEEE operations as the scalar Ray,
// so the same bits), for CPUs without AVX-512: the AVX-512 kernel's scheme
// in four-lane vectors. Every lane's state is a double, col, row and ray
// index too (exact integers), so one compare mask serves every field and
// one permutation table does AVX-512's expand and compress.
// GCC takes the target for the whole block; clang wants it on each function
// (lambdas included), which its attribute pragma does.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
namespace {

// A Ray's state, four lanes; masks are all-ones lanes of doubles. The
// lanes take rays next, next + 1, ... up to end. A dead lane (bit clear in
// `live`) has t = NaN, so it never runs (t <= t_limit is false).
struct RayLanes {
  __m256d t, t_max_c, t_max_r, px, py, col, row, ray;
  int live, next, end;
};

// As the AVX-512 LaneConstants, in doubles.
struct LaneConstants {
  __m256d dx, dy, t_delta_c, t_delta_r, t_limit, inverse_res, res;
  __m256d step_c, step_r, width, height;
  int dx_sign, dy_sign;
};

inline __m256d next_boundary(int sign, __m256d t, __m256d cell, __m256d pos, __m256d t_delta) {
  if (sign > 0) return _mm256_add_pd(t, _mm256_mul_pd(_mm256_sub_pd(_mm256_add_pd(cell, _mm256_set1_pd(1.0)), pos), t_delta));
  if (sign < 0) return _mm256_add_pd(t, _mm256_mul_pd(_mm256_sub_pd(pos, cell), t_delta));
  return t_delta;
}

// For each four-bit lane mask m: the lanes as a vector mask, and lane
// permutations (as pairs of 32-bit indices for vpermps): expand[m] sends
// the j-th value to the j-th lane set in m, compress[m] the j-th lane set
// in m to lane j. Other lanes: any.
struct Permutations {
  alignas(32) std::int64_t mask[16][4];
  alignas(32) int expand[16][8];
  alignas(32) int compress[16][8];
  constexpr Permutations() : mask(), expand(), compress() {
    for (int m = 0; m < 16; ++m) {
      for (int lane = 0; lane < 4; ++lane) {
        mask[m][lane] = (m >> lane) & 1 ? -1 : 0;
        take(expand[m], lane, lane);
        take(compress[m], lane, lane);
      }
      for (int lane = 0, rank = 0; lane < 4; ++lane)
        if ((m >> lane) & 1) {
          take(expand[m], lane, rank);
          take(compress[m], rank, lane);
          ++rank;
        }
    }
  }
  // Lane `to` of the permuted vector is lane `from` of the source.
  static constexpr void take(int* pairs, int to, int from) {
    pairs[2 * to] = 2 * from;
    pairs[2 * to + 1] = 2 * from + 1;
  }
};
constexpr Permutations kPermutations;

inline __m256d permute(__m256d v, const int* pairs) {
  return _mm256_castps_pd(
      _mm256_permutevar8x32_ps(_mm256_castpd_ps(v), _mm256_load_si256(reinterpret_cast<const __m256i*>(pairs))));
}
inline __m256d select(__m256d mask, __m256d if_set, __m256d if_clear) { return _mm256_blendv_pd(if_clear, if_set, mask); }

// The block's rays as Ray::start leaves them, by field (col and row as
// doubles), padded by 4 so a vector load from any index up to n stays
// inside. In buffers kept per thread: no allocation per block.
struct StartColumns {
  double *px, *py, *t_max_c, *t_max_r, *col, *row;
  StartColumns(const RayCaster::Origin* origins, std::size_t n, const LaneConstants& k) {
    static thread_local std::vector<double> doubles;
    const std::size_t padded = n + 4;
    if (doubles.size() < 6 * padded) doubles.resize(6 * padded);
    px = doubles.data();
    py = px + padded;
    t_max_c = py + padded;
    t_max_r = t_max_c + padded;
    col = t_max_r + padded;
    row = col + padded;
    for (std::size_t i = 0; i < n; ++i) {
      px[i] = origins[i].px;
      py[i] = origins[i].py;
      col[i] = origins[i].col;
      row[i] = origins[i].row;
    }
    const __m256d zero = _mm256_setzero_pd();
    for (std::size_t i = 0; i < n; i += 4) {
      const __m256d x = _mm256_add_pd(_mm256_loadu_pd(&px[i]), _mm256_mul_pd(zero, k.dx));
      const __m256d y = _mm256_add_pd(_mm256_loadu_pd(&py[i]), _mm256_mul_pd(zero, k.dy));
      _mm256_storeu_pd(&t_max_c[i], next_boundary(k.dx_sign, zero, _mm256_loadu_pd(&col[i]), x, k.t_delta_c));
      _mm256_storeu_pd(&t_max_r[i], next_boundary(k.dy_sign, zero, _mm256_loadu_pd(&row[i]), y, k.t_delta_r));
    }
  }
};

// Starts the lanes' next rays in the lanes of `ended_bits`, as long as
// they have rays left; the other ended lanes go dead.
inline void refill(RayLanes& r, int ended_bits, const StartColumns& s) {
  const __m256d ended = _mm256_load_pd(reinterpret_cast<const double*>(kPermutations.mask[ended_bits]));
  const int* expand = kPermutations.expand[ended_bits];
  const __m256d rank = permute(_mm256_setr_pd(0.0, 1.0, 2.0, 3.0), expand);
  r.ray = select(ended, _mm256_add_pd(_mm256_set1_pd(r.next), rank), r.ray);
  const std::size_t first = static_cast<std::size_t>(std::min(r.next, r.end));
  r.next += __builtin_popcount(ended_bits);
  const __m256d fresh = _mm256_and_pd(ended, _mm256_cmp_pd(r.ray, _mm256_set1_pd(r.end), _CMP_LT_OQ));
  r.live = (r.live & ~ended_bits) | _mm256_movemask_pd(fresh);
  // The fresh lanes are the first of the ended ones, so the same permutation
  // puts the first loaded values into them, in order.
  r.px = select(fresh, permute(_mm256_loadu_pd(&s.px[first]), expand), r.px);
  r.py = select(fresh, permute(_mm256_loadu_pd(&s.py[first]), expand), r.py);
  r.t_max_c = select(fresh, permute(_mm256_loadu_pd(&s.t_max_c[first]), expand), r.t_max_c);
  r.t_max_r = select(fresh, permute(_mm256_loadu_pd(&s.t_max_r[first]), expand), r.t_max_r);
  r.col = select(fresh, permute(_mm256_loadu_pd(&s.col[first]), expand), r.col);
  r.row = select(fresh, permute(_mm256_loadu_pd(&s.row[first]), expand), r.row);
  r.t = select(ended, _mm256_andnot_pd(fresh, _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN())), r.t);
}

// cells[index[i]] in lane i, as doubles. Four scalar loads, not vgatherdps:
// faster here (Zen 4: 1.28 s -> 1.21 s for the office table), and Intel
// CPUs with the Downfall (GDS) microcode make gathers slower still.
inline __m256d load_cells(const float* cells, __m128i index) {
  const std::uint64_t i01 = static_cast<std::uint64_t>(_mm_cvtsi128_si64(index));
  const std::uint64_t i23 = static_cast<std::uint64_t>(_mm_extract_epi64(index, 1));
  const __m128 v01 = _mm_unpacklo_ps(_mm_load_ss(cells + static_cast<std::uint32_t>(i01)), _mm_load_ss(cells + (i01 >> 32)));
  const __m128 v23 = _mm_unpacklo_ps(_mm_load_ss(cells + static_cast<std::uint32_t>(i23)), _mm_load_ss(cells + (i23 >> 32)));
  return _mm256_cvtps_pd(_mm_movelh_ps(v01, v23));
}

// Ray::step in every live lane. Returns the lanes whose ray ended (mask
// bits); `hit`: those that ended in an occupied cell, whose t is kept.
inline int step(RayLanes& r, const LaneConstants& k, const float* cells, __m256d& hit) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d running = _mm256_cmp_pd(r.t, k.t_limit, _CMP_LE_OQ);
  const __m256d col_inside = _mm256_and_pd(_mm256_cmp_pd(r.col, zero, _CMP_GE_OQ), _mm256_cmp_pd(r.col, k.width, _CMP_LT_OQ));
  const __m256d row_inside = _mm256_and_pd(_mm256_cmp_pd(r.row, zero, _CMP_GE_OQ), _mm256_cmp_pd(r.row, k.height, _CMP_LT_OQ));
  const __m256d inside = _mm256_and_pd(running, _mm256_and_pd(col_inside, row_inside));
  // Exact (below 2^31); lanes outside read cell 0 and ignore it.
  const __m256d index = _mm256_and_pd(inside, _mm256_add_pd(_mm256_mul_pd(r.row, k.width), r.col));
  const __m256d v = load_cells(cells, _mm256_cvttpd_epi32(index));
  hit = _mm256_and_pd(inside, _mm256_cmp_pd(v, zero, _CMP_LT_OQ));
  const __m256d open = _mm256_andnot_pd(hit, inside);
  const __m256d cells_clear = _mm256_mul_pd(v, k.inverse_res);
  // (An occupied cell's cells_clear is negative: no need to wait for `open`.)
  const __m256d jump = _mm256_and_pd(inside, _mm256_cmp_pd(cells_clear, _mm256_set1_pd(3.0), _CMP_GE_OQ));
  const __m256d walk = _mm256_andnot_pd(jump, open);
  const __m256d along_c = _mm256_and_pd(walk, _mm256_cmp_pd(r.t_max_c, r.t_max_r, _CMP_LT_OQ));
  const __m256d along_r = _mm256_andnot_pd(along_c, walk);

  // The jump, from the old t.
  const __m256d t_jump = _mm256_add_pd(r.t, _mm256_sub_pd(cells_clear, _mm256_set1_pd(1.5)));
  const __m256d x = _mm256_add_pd(r.px, _mm256_mul_pd(t_jump, k.dx)), y = _mm256_add_pd(r.py, _mm256_mul_pd(t_jump, k.dy));
  const __m256d col_jump = _mm256_round_pd(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  const __m256d row_jump = _mm256_round_pd(y, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);

  // min(a, b) is `a < b ? a : b`, as the scalar step's choice.
  r.t = select(jump, t_jump, select(walk, _mm256_min_pd(r.t_max_c, r.t_max_r), r.t));
  // Adding the masked delta: + 0.0 leaves any t_max (never -0.0), col or row as it is.
  r.t_max_c = select(jump, next_boundary(k.dx_sign, t_jump, col_jump, x, k.t_delta_c),
                     _mm256_add_pd(r.t_max_c, _mm256_and_pd(along_c, k.t_delta_c)));
  r.t_max_r = select(jump, next_boundary(k.dy_sign, t_jump, row_jump, y, k.t_delta_r),
                     _mm256_add_pd(r.t_max_r, _mm256_and_pd(along_r, k.t_delta_r)));
  r.col = select(jump, col_jump, _mm256_add_pd(r.col, _mm256_and_pd(along_c, k.step_c)));
  r.row = select(jump, row_jump, _mm256_add_pd(r.row, _mm256_and_pd(along_r, k.step_r)));
  return r.live & ~_mm256_movemask_pd(open);
}

void cast_block(const float* cells, int w, int h, double res, double inverse_res, const RayCaster::Origin* origins,
                std::size_t n, const RayCaster::Direction& d, double t_limit, std::optional<double>* out) {
  if (n == 0) return;
  LaneConstants k;
  k.dx = _mm256_set1_pd(d.dx);
  k.dy = _mm256_set1_pd(d.dy);
  k.t_delta_c = _mm256_set1_pd(d.t_delta_c);
  k.t_delta_r = _mm256_set1_pd(d.t_delta_r);
  k.t_limit = _mm256_set1_pd(t_limit);
  k.inverse_res = _mm256_set1_pd(inverse_res);
  k.res = _mm256_set1_pd(res);
  k.step_c = _mm256_set1_pd(d.step_c);
  k.step_r = _mm256_set1_pd(d.step_r);
  k.width = _mm256_set1_pd(w);
  k.height = _mm256_set1_pd(h);
  k.dx_sign = d.dx > 0 ? 1 : (d.dx < 0 ? -1 : 0);
  k.dy_sign = d.dy > 0 ? 1 : (d.dy < 0 ? -1 : 0);
  const StartColumns start(origins, n, k);

  // Ended rays are logged (range, or NaN for none; ray index) and written
  // to `out` in batches: no branch per ray.
  constexpr int kLog = 64;
  alignas(32) double logged_range[kLog + 4];
  alignas(32) double logged_ray[kLog + 4];
  int logged = 0;
  auto flush = [&] {
    for (int j = 0; j < logged; ++j)
      out[static_cast<std::size_t>(logged_ray[j])] =
          std::isnan(logged_range[j]) ? std::nullopt : std::optional<double>(logged_range[j]);
    logged = 0;
  };

  // Independent vectors: one's load latency overlaps the other's work (three
  // were slower: more spills). Each takes its own share of the rays: with
  // one queue, each vector's refill would wait for the other's step.
  constexpr int kGroups = 2;
  RayLanes lanes[kGroups];
  for (int g = 0; g < kGroups; ++g) {
    RayLanes& r = lanes[g];
    r.t = r.t_max_c = r.t_max_r = r.px = r.py = r.col = r.row = r.ray = _mm256_setzero_pd();
    r.live = 0;
    r.next = static_cast<int>(n * g / kGroups);
    r.end = static_cast<int>(n * (g + 1) / kGroups);
    refill(r, 0xf, start);
  }
  for (;;) {
    int any_live = 0;
#pragma GCC unroll 4
    for (RayLanes& r : lanes) {
      __m256d hit;
      const int ended_bits = step(r, k, cells, hit);
      // A branch (unlike AVX-512's eight lanes): in four lanes about two
      // steps in three end no ray, and skipping the log and refill then
      // saves more than the mispredictions cost (measured: 1.21 s -> 1.15 s).
      if (ended_bits) {
        const int* compress = kPermutations.compress[ended_bits];
        const __m256d range = select(hit, _mm256_mul_pd(r.t, k.res), _mm256_set1_pd(std::numeric_limits<double>::quiet_NaN()));
        _mm256_storeu_pd(logged_range + logged, permute(range, compress));
        _mm256_storeu_pd(logged_ray + logged, permute(r.ray, compress));
        logged += __builtin_popcount(ended_bits);
        refill(r, ended_bits, start);
      }
      any_live |= r.live;
    }
    if (logged > kLog - 4 * kGroups) flush();
    if (!any_live) break;
  }
  flush();
}

}  // namespace
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

void cast_block_avx2(const float* cells, int w, int h, double res, double inverse_res, const RayCaster::Origin* origins,
                     std::size_t n, const RayCaster::Direction& d, double t_limit, std::optional<double>* out) {
  cast_block(cells, w, h, res, inverse_res, origins, n, d, t_limit, out);
}

}  // namespace world::ray_cast_simd

#endif
