#include "world/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace world {

namespace {

void check_field(const OccupancyGrid& g, const DistanceField* clearance) {
  if (clearance && (clearance->width() != g.width() || clearance->height() != g.height() ||
                    clearance->resolution() != g.resolution() || clearance->origin() != g.origin()))
    throw std::invalid_argument("cast_ray: the clearance field was not built from this grid");
}

// The one traversal behind cast_ray, cast_ray_along, RayCaster::cast and
// RayCaster::cast_block: one ray's state, stepped a cell (or a jump) at a
// time. inverse_res: 1 / res; t_limit: the maximum range in cells
// (max_range / res). `cell(i)` reads cell i: negative when occupied, else
// its clearance in metres (0 when there is no field, so no jump).
struct Ray {
  double px, py, dx, dy, t_delta_c, t_delta_r, t_limit;
  int step_c, step_r;
  double t;                 // ray parameter in cells at which the current cell is entered (or jumped into)
  double t_max_c, t_max_r;  // parameters at which the ray crosses the next column / row boundary
  int col, row;

  void start(const RayCaster::Origin& o, const RayCaster::Direction& d, double limit) {
    px = o.px;
    py = o.py;
    dx = d.dx;
    dy = d.dy;
    t_delta_c = d.t_delta_c;
    t_delta_r = d.t_delta_r;
    step_c = d.step_c;
    step_r = d.step_r;
    t_limit = limit;
    t = 0.0;
    col = o.col;
    row = o.row;
    boundaries();
  }
  // (t_delta is inf along an axis, so the third case reads inf.)
  void boundaries() {
    const double x = px + t * dx, y = py + t * dy;
    t_max_c = dx > 0 ? t + (col + 1 - x) * t_delta_c : (dx < 0 ? t + (x - col) * t_delta_c : t_delta_c);
    t_max_r = dy > 0 ? t + (row + 1 - y) * t_delta_r : (dy < 0 ? t + (y - row) * t_delta_r : t_delta_r);
  }
  // False while the ray goes on; true once it has ended, with `hit` set
  // (nothing: it left the grid or passed t_limit).
  template <class Cell>
  bool step(int w, int h, double res, double inverse_res, const Cell& cell, std::optional<double>& hit) {
    if (!(t <= t_limit)) {
      hit = std::nullopt;
      return true;
    }
    // One unsigned compare per axis: a negative index wraps to a large one.
    if (static_cast<unsigned>(col) >= static_cast<unsigned>(w) || static_cast<unsigned>(row) >= static_cast<unsigned>(h)) {
      hit = std::nullopt;
      return true;
    }
    const float v = cell(static_cast<std::size_t>(row) * w + col);
    if (v < 0.0f) {
      hit = t * res;
      return true;
    }
    // Occupied cell centres are >= this many cells from this cell's centre,
    // so none comes within that minus sqrt(2) of any point in it.
    const double cells_clear = v * inverse_res;
    if (cells_clear >= 3.0) {
      t += cells_clear - 1.5;
      col = static_cast<int>(std::floor(px + t * dx));
      row = static_cast<int>(std::floor(py + t * dy));
      boundaries();
      return false;
    }
    // Branch-free: which boundary comes first is data-dependent and
    // mispredicts often.
    const bool along_c = t_max_c < t_max_r;
    t = along_c ? t_max_c : t_max_r;
    t_max_c = along_c ? t_max_c + t_delta_c : t_max_c;
    t_max_r = along_c ? t_max_r : t_max_r + t_delta_r;
    col += along_c ? step_c : 0;
    row += along_c ? 0 : step_r;
    return false;
  }
};

template <class Cell>
std::optional<double> traverse(int w, int h, double res, double inverse_res, const RayCaster::Origin& o,
                               const RayCaster::Direction& d, double t_limit, const Cell& cell) {
  Ray r;
  r.start(o, d, t_limit);
  std::optional<double> hit;
  while (!r.step(w, h, res, inverse_res, cell, hit)) {
  }
  return hit;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define DSMCL_RAY_CAST_SIMD 1
// cast_block in AVX-512, chosen at run time (the build stays x86-64
// baseline): eight rays per vector, each step computing both the jump and
// the cell step and keeping the one its lane takes, so no branch depends on
// the map. With -ffp-contract=off these are the scalar Ray's operations in
// vector form (IEEE add, mul, floor), so every range has the same bits.
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq")
// GCC 12's own _mm512_undefined_pd trips this (GCC bug 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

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

#pragma GCC diagnostic pop
#pragma GCC pop_options

bool cpu_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
}

// cast_block in AVX2 (no FMA: the same IEEE operations as the scalar Ray,
// so the same bits), for CPUs without AVX-512: the AVX-512 kernel's scheme
// in four-lane vectors. Every lane's state is a double, col, row and ray
// index too (exact integers), so one compare mask serves every field and
// one permutation table does AVX-512's expand and compress.
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {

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

}  // namespace avx2
#pragma GCC pop_options

bool cpu_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
#endif

}  // namespace

RayCaster::Direction::Direction(double dx_, double dy_) : dx(dx_), dy(dy_) {
  const double inf = std::numeric_limits<double>::infinity();
  step_c = dx > 0 ? 1 : -1;
  step_r = dy > 0 ? 1 : -1;
  t_delta_c = dx != 0 ? std::abs(1.0 / dx) : inf;
  t_delta_r = dy != 0 ? std::abs(1.0 / dy) : inf;
}

RayCaster::RayCaster(const OccupancyGrid& g, const DistanceField* clearance)
    : width_(g.width()),
      height_(g.height()),
      resolution_(g.resolution()),
      inverse_resolution_(1.0 / g.resolution()),
      origin_(g.origin()) {
  check_field(g, clearance);
  cells_.resize(g.cells().size());
  for (std::size_t i = 0; i < cells_.size(); ++i)
    cells_[i] = g.cells()[i] == OccupancyGrid::kOccupied ? -1.0f : (clearance ? clearance->data()[i] : 0.0f);
}

std::optional<double> RayCaster::cast(const Origin& o, const Direction& d, double max_range) const {
  const float* v = cells_.data();
  return traverse(width_, height_, resolution_, inverse_resolution_, o, d, max_range / resolution_,
                          [v](std::size_t i) { return v[i]; });
}

bool RayCaster::has(Instructions instructions) {
#ifdef DSMCL_RAY_CAST_SIMD
  static const bool avx512 = cpu_has_avx512(), avx2 = cpu_has_avx2();
  if (instructions == Instructions::kAvx512) return avx512;
  if (instructions == Instructions::kAvx2) return avx2;
  return true;
#else
  return instructions == Instructions::kBest || instructions == Instructions::kBaseline;
#endif
}

RayCaster::Instructions RayCaster::best() {
  if (has(Instructions::kAvx512)) return Instructions::kAvx512;
  if (has(Instructions::kAvx2)) return Instructions::kAvx2;
  return Instructions::kBaseline;
}

void RayCaster::cast_block(const Origin* origins, std::size_t n, const Direction& d, double max_range,
                           std::optional<double>* out, Instructions instructions) const {
  if (instructions == Instructions::kBest) instructions = best();
  if (!has(instructions)) instructions = Instructions::kBaseline;
#ifdef DSMCL_RAY_CAST_SIMD
  // Their ray and cell indices are 32-bit lanes; the AVX2 kernel reads cell 0
  // in lanes outside the grid.
  constexpr std::size_t kChunk = std::size_t{1} << 24;
  if (instructions != Instructions::kBaseline && !cells_.empty() && cells_.size() <= static_cast<std::size_t>(INT32_MAX)) {
    auto* kernel = instructions == Instructions::kAvx512 ? cast_block_avx512 : avx2::cast_block;
    for (std::size_t begin = 0; begin < n; begin += kChunk)
      kernel(cells_.data(), width_, height_, resolution_, inverse_resolution_, origins + begin,
             std::min(kChunk, n - begin), d, max_range / resolution_, out + begin);
    return;
  }
#endif
  // kLanes rays in turn, one step each: their dependency chains (each step
  // waits for the last) overlap; a lane whose ray ends takes the next.
  constexpr int kLanes = 4;
  const float* v = cells_.data();
  auto cell = [v](std::size_t i) { return v[i]; };
  const double t_limit = max_range / resolution_;
  Ray lanes[kLanes];
  std::size_t index[kLanes];
  bool live[kLanes];
  std::size_t next = 0;
  int active = 0;
  for (int k = 0; k < kLanes; ++k) {
    live[k] = next < n;
    if (live[k]) {
      lanes[k].start(origins[next], d, t_limit);
      index[k] = next++;
      ++active;
    }
  }
  while (active > 0)
    for (int k = 0; k < kLanes; ++k) {
      if (!live[k] || !lanes[k].step(width_, height_, resolution_, inverse_resolution_, cell, out[index[k]])) continue;
      if (next < n) {
        lanes[k].start(origins[next], d, t_limit);
        index[k] = next++;
      } else {
        live[k] = false;
        --active;
      }
    }
}

std::optional<double> cast_ray(const OccupancyGrid& g, const Eigen::Vector2d& origin, double angle, double max_range,
                               const DistanceField* clearance) {
  return cast_ray_along(g, origin, std::cos(angle), std::sin(angle), max_range, clearance);
}

std::optional<double> cast_ray_along(const OccupancyGrid& g, const Eigen::Vector2d& origin, double dx, double dy,
                                     double max_range, const DistanceField* clearance) {
  check_field(g, clearance);
  const std::int8_t* cells = g.cells().data();
  const RayCaster::Direction d(dx, dy);
  const double res = g.resolution(), inverse_res = 1.0 / res;
  // Position in cell units.
  const double px = (origin.x() - g.origin().x()) / res, py = (origin.y() - g.origin().y()) / res;
  const RayCaster::Origin o{px, py, static_cast<int>(std::floor(px)), static_cast<int>(std::floor(py))};
  const double t_limit = max_range / res;
  if (!clearance)
    return traverse(g.width(), g.height(), res, inverse_res, o, d, t_limit,
                    [cells](std::size_t i) { return cells[i] == OccupancyGrid::kOccupied ? -1.0f : 0.0f; });
  const float* field = clearance->data().data();
  return traverse(g.width(), g.height(), res, inverse_res, o, d, t_limit, [cells, field](std::size_t i) {
    return cells[i] == OccupancyGrid::kOccupied ? -1.0f : field[i];
  });
}

}  // namespace world
