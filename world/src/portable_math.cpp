#include "world/portable_math.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "world/cpu_features.h"

namespace world {

namespace {

std::uint64_t bits_of(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
double double_of(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

// Adding 1.5 x 2^52 rounds a double below 2^51 to an integer (to nearest),
// which then stands in the low bits of the sum's representation.
constexpr double kShifter = 0x1.8p52;

// fdlibm's e_rem_pio2.c: pi/2 in pieces of 33 bits, so that n times a
// piece is exact for |n| < 2^20.
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
constexpr double kPio2Part1 = 1.57079632673412561417e+00;
constexpr double kPio2Part2 = 6.07710050630396597660e-11;
constexpr double kPio2Part2Tail = 2.02226624879595063154e-21;  // pi/2 - part1 - part2
constexpr double kSinCosLimit = 0x1p19 * M_PI;                 // |n| < 2^19

// fdlibm's k_sin.c and k_cos.c (FreeBSD's form): sin and cos on
// [-pi/4, pi/4], error below 2^-58 relative.
constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                 kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                 kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                 kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                 kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;

// fdlibm's e_exp.c: ln 2 in two pieces (k ln2_hi exact for |k| < 2^11) and
// the rational approximation's coefficients.
constexpr double kInvLn2 = 1.44269504088896338700e+00;
constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
constexpr double kP1 = 1.66666666666666019037e-01, kP2 = -2.77777777770155933842e-03,
                 kP3 = 6.61375632143793436117e-05, kP4 = -1.65339022054652515390e-06,
                 kP5 = 4.13813679705723846039e-08;
constexpr double kExpOverflow = 7.09782712893383973096e+02, kExpUnderflow = -7.45133219101941108420e+02;

// Straight-line code (selects, no branches), so that a loop of it
// vectorises. Arguments beyond kSinCosLimit give garbage, fixed by the caller.
[[gnu::always_inline]] inline void sincos_reduced(double x, double& sin_x, double& cos_x) {
  const double shifted = x * kTwoOverPi + kShifter;
  const double n = shifted - kShifter;
  const std::uint64_t quadrant = bits_of(shifted);  // n mod 4 in its low bits (two's complement)
  // __ieee754_rem_pio2's medium case (its second round, taken always):
  // x - n pi/2 as a head y0 and a tail y1.
  const double r1 = x - n * kPio2Part1;
  const double w = n * kPio2Part2;
  const double r2 = r1 - w;
  const double w2 = n * kPio2Part2Tail - ((r1 - r2) - w);
  const double y0 = r2 - w2;
  const double y1 = (r2 - y0) - w2;
  // __kernel_sin(y0, y1, 1) and __kernel_cos(y0, y1).
  const double z = y0 * y0, zz = z * z;
  const double rs = kS2 + z * (kS3 + z * kS4) + z * zz * (kS5 + z * kS6);
  const double v = z * y0;
  const double sin_r = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * kS1);
  const double rc = z * (kC1 + z * (kC2 + z * kC3)) + zz * zz * (kC4 + z * (kC5 + z * kC6));
  const double hz = 0.5 * z;
  const double one_minus = 1.0 - hz;
  const double cos_r = one_minus + (((1.0 - one_minus) - hz) + (z * rc - y0 * y1));
  // Quadrant q: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s).
  const std::uint64_t odd = 0 - (quadrant & 1);
  const std::uint64_t sb = bits_of(sin_r), cb = bits_of(cos_r);
  sin_x = double_of(((sb & ~odd) | (cb & odd)) ^ ((quadrant & 2) << 62));
  cos_x = double_of(((cb & ~odd) | (sb & odd)) ^ (((quadrant + 1) & 2) << 62));
}

[[gnu::always_inline]] inline bool sincos_in_range(double x) { return std::abs(x) <= kSinCosLimit; }  // false for NaN

[[gnu::always_inline]] inline double exp_inline(double x) {
  const double shifted = x * kInvLn2 + kShifter;
  const double k = shifted - kShifter;
  const double hi = x - k * kLn2Hi;
  const double lo = k * kLn2Lo;
  const double r = hi - lo;
  const double t = r * r;
  const double c = r - t * (kP1 + t * (kP2 + t * (kP3 + t * (kP4 + t * kP5))));
  const double y = 1.0 - ((lo - (r * c) / (2.0 - c)) - hi);
  // 2^k as two normal powers of two (k from -1075 to 1024): the first
  // product is exact, the second rounds once, into the subnormals too.
  const double half_shifted = k * 0.5 + kShifter;
  const double k1 = half_shifted - kShifter;
  const double k2_shifted = (k - k1) + kShifter;
  const std::uint64_t base = bits_of(kShifter) - 1023;
  const double scale1 = double_of((bits_of(half_shifted) - base) << 52);
  const double scale2 = double_of((bits_of(k2_shifted) - base) << 52);
  const double e = y * scale1 * scale2;
  // Beyond the thresholds the above is garbage (k out of the scaling's
  // range), replaced by masks: no branch. NaN stays NaN.
  const std::uint64_t over = 0 - static_cast<std::uint64_t>(x > kExpOverflow);
  const std::uint64_t under = 0 - static_cast<std::uint64_t>(x < kExpUnderflow);
  const std::uint64_t inf = bits_of(std::numeric_limits<double>::infinity());
  return double_of(((bits_of(e) & ~over) | (inf & over)) & ~under);
}

constexpr std::size_t kBlock = 32;

// One block: copied in and out, so that the loop's count is fixed and its
// arrays cannot alias (what lets GCC vectorise it at -O2).
[[gnu::always_inline]] inline void sincos_block_of(const double* x, double* sin_x, double* cos_x) {
  double in[kBlock], s[kBlock], c[kBlock];
  std::memcpy(in, x, sizeof in);
  for (std::size_t j = 0; j < kBlock; ++j) sincos_reduced(in[j], s[j], c[j]);
  std::memcpy(sin_x, s, sizeof s);
  std::memcpy(cos_x, c, sizeof c);
}
[[gnu::always_inline]] inline void exp_block_of(const double* x, double* out) {
  double in[kBlock], e[kBlock];
  std::memcpy(in, x, sizeof in);
  for (std::size_t j = 0; j < kBlock; ++j) e[j] = exp_inline(in[j]);
  std::memcpy(out, e, sizeof e);
}

void sincos_block(const double* x, double* sin_x, double* cos_x) { sincos_block_of(x, sin_x, cos_x); }
void exp_block(const double* x, double* out) { exp_block_of(x, out); }
#if defined(__x86_64__)
// The same operations four lanes at a time (no FMA: the same bits).
__attribute__((target("avx2"))) void sincos_block_avx2(const double* x, double* sin_x, double* cos_x) {
  sincos_block_of(x, sin_x, cos_x);
}
__attribute__((target("avx2"))) void exp_block_avx2(const double* x, double* out) { exp_block_of(x, out); }
// Eight lanes where the CPU has AVX-512 (again no FMA: the same bits).
__attribute__((target("avx512f,avx512dq,prefer-vector-width=512"))) void sincos_block_avx512(const double* x,
                                                                                            double* sin_x,
                                                                                            double* cos_x) {
  sincos_block_of(x, sin_x, cos_x);
}
__attribute__((target("avx512f,avx512dq,prefer-vector-width=512"))) void exp_block_avx512(const double* x, double* out) {
  exp_block_of(x, out);
}
#endif

detail::VectorWidth usable(detail::VectorWidth wanted) {
  return std::min(wanted, detail::widest_vector_width());
}

// Whole blocks in place, the tail through a padded block.
template <class Block>
void by_blocks(const double* x, std::size_t n, double* a, double* b, const Block& block) {
  std::size_t i = 0;
  for (; i + kBlock <= n; i += kBlock) block(x + i, a + i, b ? b + i : nullptr);
  if (i == n) return;
  double in[kBlock] = {}, out_a[kBlock], out_b[kBlock];
  std::memcpy(in, x + i, (n - i) * sizeof(double));
  block(in, out_a, b ? out_b : nullptr);
  std::memcpy(a + i, out_a, (n - i) * sizeof(double));
  if (b) std::memcpy(b + i, out_b, (n - i) * sizeof(double));
}

}  // namespace

void portable_sincos(double x, double& sin_x, double& cos_x) {
  if (!sincos_in_range(x)) {
    sin_x = std::sin(x);
    cos_x = std::cos(x);
    return;
  }
  sincos_reduced(x, sin_x, cos_x);
}

void portable_sincos(const double* x, std::size_t n, double* sin_x, double* cos_x) {
  detail::portable_sincos_width(x, n, sin_x, cos_x, detail::VectorWidth::kAvx512);
}

double portable_exp(double x) { return exp_inline(x); }

void portable_exp(const double* x, std::size_t n, double* out) {
  detail::portable_exp_width(x, n, out, detail::VectorWidth::kAvx512);
}

namespace detail {

VectorWidth widest_vector_width() {
  if (cpu_has_avx512()) return VectorWidth::kAvx512;
  if (cpu_has_avx2()) return VectorWidth::kAvx2;
  return VectorWidth::kBaseline;
}

void portable_sincos_width(const double* x, std::size_t n, double* sin_x, double* cos_x, VectorWidth width) {
  switch (usable(width)) {
#if defined(__x86_64__)
    case VectorWidth::kAvx512:
      by_blocks(x, n, sin_x, cos_x, [](const double* in, double* s, double* c) { sincos_block_avx512(in, s, c); });
      break;
    case VectorWidth::kAvx2:
      by_blocks(x, n, sin_x, cos_x, [](const double* in, double* s, double* c) { sincos_block_avx2(in, s, c); });
      break;
#endif
    default:
      by_blocks(x, n, sin_x, cos_x, [](const double* in, double* s, double* c) { sincos_block(in, s, c); });
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!sincos_in_range(x[i])) portable_sincos(x[i], sin_x[i], cos_x[i]);
}

void portable_exp_width(const double* x, std::size_t n, double* out, VectorWidth width) {
  switch (usable(width)) {
#if defined(__x86_64__)
    case VectorWidth::kAvx512:
      by_blocks(x, n, out, nullptr, [](const double* in, double* e, double*) { exp_block_avx512(in, e); });
      break;
    case VectorWidth::kAvx2:
      by_blocks(x, n, out, nullptr, [](const double* in, double* e, double*) { exp_block_avx2(in, e); });
      break;
#endif
    default:
      by_blocks(x, n, out, nullptr, [](const double* in, double* e, double*) { exp_block(in, e); });
  }
}

}  // namespace detail

}  // namespace world
