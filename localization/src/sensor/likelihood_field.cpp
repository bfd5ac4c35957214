#include "localization/sensor/likelihood_field.h"

#include <emmintrin.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

#include "localization/particles.h"
#include "localization/sensor/laser_beams.h"
#include "world/cpu_features.h"

namespace localization {

// What the kernel reads of the model.
struct FieldKernel {
  const float* bx;  // selected beams' end points, robot frame, in cells
  const float* by;
  std::size_t n;
  const std::uint8_t* code;  // per cell, then the off-map code
  const float* log_p_of_code;        // the field that weighs
  const double* pair_log_p_of_code;  // the default and the tracking field's floats, one entry per code
  double origin_x, origin_y, inverse_resolution;
  int width, height;
};

namespace {

// Float, in cell units: exact enough for cell lookups on maps up to 4096
// cells a side, and 4 beams per SSE2 instruction (8 per AVX2 one). The index
// loop has no branch and no reduction, so GCC vectorizes it (this file is
// built with loop vectorization, see CMakeLists.txt); the sums stay scalar,
// in order, so every instruction set gives the same bits.
// The cells of end points [first, first + count) for a robot at (x0, y0)
// in cells, heading (c, s); off-map end points get the off-map cell.
__attribute__((always_inline)) inline void end_point_cells(const FieldKernel& f, float x0, float y0, float c, float s,
                                                           std::size_t first, std::size_t count, std::int32_t* cell) {
  const float w = static_cast<float>(f.width), h = static_cast<float>(f.height);
  const std::int32_t outside = f.width * f.height;  // coded 255
  const float* bx = f.bx;
  const float* by = f.by;
  const std::int32_t width = f.width;
  for (std::size_t k = 0; k < count; ++k) {
    const float fx = x0 + c * bx[first + k] - s * by[first + k];
    const float fy = y0 + s * bx[first + k] + c * by[first + k];
    // The comparisons also reject NaN.
    // Bitwise &: no branch, so the loop vectorizes.
    const bool inside = (fx >= 0.0f) & (fy >= 0.0f) & (fx < w) & (fy < h);
    // Clamped first so the conversion is defined for any end point.
    const float cx = std::min(std::max(fx, 0.0f), w - 1.0f), cy = std::min(std::max(fy, 0.0f), h - 1.0f);
    const std::int32_t index = static_cast<std::int32_t>(cy) * width + static_cast<std::int32_t>(cx);
    cell[k] = inside ? index : outside;
  }
}

// Sums of log p over the beams by one table (kPair false) or by two read
// at the same codes (kPair: the tracking field's into *tracking_sum). Each
// table's sum is the same four running sums in the same order either way,
// so a pair gives each table's single bits: the pair's sums are the two
// lanes of SSE2 doubles (x86-64 baseline), one load, conversion and add
// for both tables' floats of a beam. The heading comes as its cos and sin
// (doubles, as world::portable_sincos gives them).
template <bool kPair>
__attribute__((always_inline)) inline double field_sums(const FieldKernel& f, double x, double y, double cos_theta,
                                                        double sin_theta, double* tracking_sum) {
  const float c = static_cast<float>(cos_theta), s = static_cast<float>(sin_theta);
  const float x0 = static_cast<float>((x - f.origin_x) * f.inverse_resolution);
  const float y0 = static_cast<float>((y - f.origin_y) * f.inverse_resolution);
  const std::size_t n = f.n;
  const std::uint8_t* code = f.code;
  const float* log_p = f.log_p_of_code;
  double sum0 = 0.0, sum1 = 0.0, sum2 = 0.0, sum3 = 0.0;
  // The pair's: (default, tracking) as doubles, each lane the sums above.
  __m128d p0 = _mm_setzero_pd(), p1 = p0, p2 = p0, p3 = p0;
  const auto pair_of = [&f](std::uint8_t code_of_cell) {
    return _mm_cvtps_pd(_mm_castpd_ps(_mm_load_sd(f.pair_log_p_of_code + code_of_cell)));
  };
  constexpr std::size_t kBlock = 64;
  std::int32_t cell[kBlock];
  for (std::size_t first = 0; first < n; first += kBlock) {
    const std::size_t count = std::min(kBlock, n - first);
    end_point_cells(f, x0, y0, c, s, first, count, cell);
    // Four sums: one running sum is a chain of dependent adds (4 cycles
    // each) that costs more than the rest of the loop.
    std::size_t k = 0;
    for (; k + 4 <= count; k += 4) {
      const std::uint8_t c0 = code[cell[k]], c1 = code[cell[k + 1]], c2 = code[cell[k + 2]], c3 = code[cell[k + 3]];
      if constexpr (kPair) {
        p0 = _mm_add_pd(p0, pair_of(c0));
        p1 = _mm_add_pd(p1, pair_of(c1));
        p2 = _mm_add_pd(p2, pair_of(c2));
        p3 = _mm_add_pd(p3, pair_of(c3));
      } else {
        sum0 += log_p[c0];
        sum1 += log_p[c1];
        sum2 += log_p[c2];
        sum3 += log_p[c3];
      }
    }
    for (; k < count; ++k) {
      const std::uint8_t ck = code[cell[k]];
      if constexpr (kPair)
        p0 = _mm_add_pd(p0, pair_of(ck));
      else
        sum0 += log_p[ck];
    }
  }
  if constexpr (kPair) {
    const __m128d both = _mm_add_pd(_mm_add_pd(p0, p1), _mm_add_pd(p2, p3));
    *tracking_sum = _mm_cvtsd_f64(_mm_unpackhi_pd(both, both));
    return _mm_cvtsd_f64(both);
  }
  return (sum0 + sum1) + (sum2 + sum3);
}

__attribute__((always_inline)) inline double field_log_likelihood(const FieldKernel& f, double x, double y, double theta) {
  double s, c;
  world::portable_sincos(theta, s, c);
  return field_sums<false>(f, x, y, c, s, nullptr);
}

// Particles [0, n) of arrays that start at the range's first: their
// headings' cos and sin from `headings` (at the same offset) when given.
struct ParticleRange {
  const double* x;
  const double* y;
  const double* theta;
  const double* cos_theta;  // or null
  const double* sin_theta;
  std::size_t n;
};

ParticleRange range_of(const ParticleSet& p, std::size_t begin, std::size_t end, const Headings* headings) {
  return {p.x.data() + begin, p.y.data() + begin, p.theta.data() + begin,
          headings ? headings->cos.data() + begin : nullptr, headings ? headings->sin.data() + begin : nullptr,
          end - begin};
}

template <bool kPair>
__attribute__((always_inline)) inline void field_range(const FieldKernel& f, const ParticleRange& r, double* out,
                                                       double* tracking_out) {
  if (r.cos_theta) {
    for (std::size_t i = 0; i < r.n; ++i)
      out[i] = field_sums<kPair>(f, r.x[i], r.y[i], r.cos_theta[i], r.sin_theta[i], kPair ? tracking_out + i : nullptr);
    return;
  }
  // Without the headings' cache: theirs by chunks (the array form, vectorised).
  constexpr std::size_t kChunk = 256;
  double sin_theta[kChunk], cos_theta[kChunk];
  for (std::size_t begin = 0; begin < r.n; begin += kChunk) {
    const std::size_t m = std::min(kChunk, r.n - begin);
    world::portable_sincos(r.theta + begin, m, sin_theta, cos_theta);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t i = begin + j;
      out[i] = field_sums<kPair>(f, r.x[i], r.y[i], cos_theta[j], sin_theta[j], kPair ? tracking_out + i : nullptr);
    }
  }
}

double field_log_likelihood_portable(const FieldKernel& f, double x, double y, double theta) {
  return field_log_likelihood(f, x, y, theta);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define DSMCL_LIKELIHOOD_FIELD_AVX2 1
// The same code for CPUs with AVX2, chosen at run time: the build stays
// x86-64 baseline (no -march), and with -ffp-contract=off the float
// arithmetic is the same operations in either instruction set.
__attribute__((target("avx2"))) void field_log_likelihoods_avx2(const FieldKernel& f, const ParticleRange& r,
                                                                double* out) {
  field_range<false>(f, r, out, nullptr);
}

__attribute__((target("avx2"))) void field_log_likelihood_pairs_avx2(const FieldKernel& f, const ParticleRange& r,
                                                                     double* out, double* tracking_out) {
  field_range<true>(f, r, out, tracking_out);
}

#endif

}  // namespace

LikelihoodFieldModel::LikelihoodFieldModel(const LikelihoodFieldParams& params, const world::OccupancyGrid& grid)
    : params_(params) {
  // Distance of free cells to the nearest occupied one, and of occupied cells
  // to the nearest non-occupied one (the grid with roles swapped); half a
  // cell less, so both sides of a face read half a cell.
  const double half_cell = 0.5 * grid.resolution();
  const double cap = params.max_obstacle_distance + half_cell;
  const world::DistanceField to_occupied(grid, cap);
  world::OccupancyGrid swapped(grid.width(), grid.height(), grid.resolution(), grid.origin());
  for (int r = 0; r < grid.height(); ++r)
    for (int c = 0; c < grid.width(); ++c)
      swapped.set(c, r, grid.at(c, r) == world::OccupancyGrid::kOccupied ? world::OccupancyGrid::kFree
                                                                        : world::OccupancyGrid::kOccupied);
  const world::DistanceField to_free(swapped, cap);
  surface_distance_.resize(grid.cells().size());
  for (std::size_t i = 0; i < surface_distance_.size(); ++i) {
    const bool occupied = grid.cells()[i] == world::OccupancyGrid::kOccupied;
    const double d = occupied ? to_free.data()[i] : to_occupied.data()[i];
    surface_distance_[i] = static_cast<float>(std::clamp(d - half_cell, 0.0, params.max_obstacle_distance));
  }
  // One extra cell at the end stands for "off the map" (coded as far).
  distance_code_.assign(surface_distance_.size() + 1, 255);
  for (std::size_t i = 0; i < surface_distance_.size(); ++i)
    distance_code_[i] = static_cast<std::uint8_t>(std::lround(surface_distance_[i] / params.max_obstacle_distance * 255.0));
  origin_x_ = grid.origin().x();
  origin_y_ = grid.origin().y();
  inverse_resolution_ = 1.0 / grid.resolution();
  width_ = grid.width();
  height_ = grid.height();
  use_avx2_ = avx2_available();
}

bool LikelihoodFieldModel::avx2_available() {
#ifdef DSMCL_LIKELIHOOD_FIELD_AVX2
  return world::cpu_has_avx2();
#else
  return false;
#endif
}

double LikelihoodFieldModel::mixture_log_p(double d, double hit_stddev, double random_weight, double max_range) const {
  assert(max_range > 0.0);
  d = std::min(d, params_.max_obstacle_distance);
  const double s = hit_stddev;
  return std::log(params_.hit_weight * std::exp(-d * d / (2.0 * s * s)) + random_weight / max_range);
}

double LikelihoodFieldModel::log_p_at_distance(double d, double max_range) const {
  return mixture_log_p(d, params_.hit_stddev, params_.random_weight, max_range);
}

double LikelihoodFieldModel::tracking_log_p_at_distance(double d, double max_range) const {
  assert(has_tracking_field());
  return mixture_log_p(d, params_.tracking_hit_stddev, params_.tracking_random_weight, max_range);
}

std::shared_ptr<const FieldTables> LikelihoodFieldModel::build_tables(double max_range) const {
  auto t = std::make_shared<FieldTables>();
  t->max_range = max_range;
  for (int code = 0; code < 256; ++code)
    t->log_p_of_code[code] = static_cast<float>(log_p_at_distance(code / 255.0 * params_.max_obstacle_distance, max_range));
  if (has_tracking_field())
    for (int code = 0; code < 256; ++code)
      t->tracking_log_p_of_code[code] =
          static_cast<float>(tracking_log_p_at_distance(code / 255.0 * params_.max_obstacle_distance, max_range));
  for (int code = 0; code < 256; ++code) {
    const float both[2] = {t->log_p_of_code[code], t->tracking_log_p_of_code[code]};
    std::memcpy(&t->pair_log_p_of_code[code], both, sizeof both);
  }
  return t;
}

FieldScan LikelihoodFieldModel::read(const world::LaserScan& scan) {
  const double max_range = effective_max_range(scan, params_.max_range);
  if (!tables_ || max_range != tables_->max_range) tables_ = build_tables(max_range);
  FieldScan s;
  s.tables = tables_;
  for (const LaserBeam& b : select_beams(scan, params_.max_beams, max_range, false)) {
    s.end_x.push_back(static_cast<float>(b.end_x * inverse_resolution_));
    s.end_y.push_back(static_cast<float>(b.end_y * inverse_resolution_));
  }
  return s;
}

FieldKernel LikelihoodFieldModel::kernel(const FieldScan& scan, Field field) const {
  const FieldTables& t = *scan.tables;
  const float* selected = field == Field::kTracking ? t.tracking_log_p_of_code : t.log_p_of_code;
  return {scan.end_x.data(), scan.end_y.data(), scan.end_x.size(), distance_code_.data(), selected,
          t.pair_log_p_of_code, origin_x_, origin_y_, inverse_resolution_, width_, height_};
}

double LikelihoodFieldModel::log_likelihood(const FieldScan& scan, double x, double y, double theta, Field field) const {
  return field_log_likelihood_portable(kernel(scan, field), x, y, theta);
}

void LikelihoodFieldModel::log_likelihoods(const FieldScan& scan, Field field, const ParticleSet& p, std::size_t begin,
                                           std::size_t end, double* out, const Headings* headings) const {
  const FieldKernel f = kernel(scan, field);
  const ParticleRange r = range_of(p, begin, end, headings);
#ifdef DSMCL_LIKELIHOOD_FIELD_AVX2
  if (use_avx2_) {
    field_log_likelihoods_avx2(f, r, out);
    return;
  }
#endif
  field_range<false>(f, r, out, nullptr);
}

void LikelihoodFieldModel::log_likelihood_pairs(const FieldScan& scan, const ParticleSet& p, std::size_t begin,
                                                std::size_t end, double* out, double* tracking_out,
                                                const Headings* headings) const {
  assert(has_tracking_field());
  const FieldKernel f = kernel(scan, Field::kDefault);  // the pair table
  const ParticleRange r = range_of(p, begin, end, headings);
#ifdef DSMCL_LIKELIHOOD_FIELD_AVX2
  if (use_avx2_) {
    field_log_likelihood_pairs_avx2(f, r, out, tracking_out);
    return;
  }
#endif
  field_range<true>(f, r, out, tracking_out);
}

}  // namespace localization
