// world/portable_math.h: fdlibm's accuracy (under 1 ulp against long
// double references), its special cases, and the same bits from the
// scalar form, the array form and both vector widths.
#include "world/portable_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace world {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// |got - want| in units of the last place of want (as a double).
double ulps(double got, long double want) {
  const double w = static_cast<double>(want);
  if (w == 0.0) return got == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  const double ulp = std::max(std::ldexp(1.0, std::ilogb(w) - 52), std::numeric_limits<double>::denorm_min());
  return static_cast<double>(std::fabs(static_cast<long double>(got) - want) / ulp);
}

std::vector<double> angles(std::size_t n, double range, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-range, range);
  std::vector<double> x(n);
  for (double& v : x) v = u(rng);
  return x;
}

TEST(PortableMath, SinAndCosAreWithinOneUlp) {
  // The filter's headings (a few turns), then large arguments up to the
  // reduction's limit, then near multiples of pi/2 (the reduction's hard case).
  std::vector<double> x = angles(200000, 4 * M_PI, 1);
  const std::vector<double> large = angles(50000, 1e6, 2);
  x.insert(x.end(), large.begin(), large.end());
  for (int k = -64; k <= 64; ++k)
    for (double d : {-1e-9, -1e-15, 0.0, 1e-15, 1e-9}) x.push_back(k * M_PI_2 + d);
  double worst_sin = 0.0, worst_cos = 0.0;
  for (double v : x) {
    double s, c;
    portable_sincos(v, s, c);
    worst_sin = std::max(worst_sin, ulps(s, sinl(static_cast<long double>(v))));
    worst_cos = std::max(worst_cos, ulps(c, cosl(static_cast<long double>(v))));
  }
  EXPECT_LT(worst_sin, 1.0);
  EXPECT_LT(worst_cos, 1.0);
}

TEST(PortableMath, ExpIsWithinOneUlpDownToTheSubnormals) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-745.0, 709.7), narrow(-1.0, 1.0), weights(-60.0, 0.0);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i)
    for (double v : {wide(rng), narrow(rng), weights(rng)})
      worst = std::max(worst, ulps(portable_exp(v), expl(static_cast<long double>(v))));
  EXPECT_LT(worst, 1.0);
  // Subnormal results: within one subnormal step.
  for (double v = -745.0; v < -708.0; v += 0.37) {
    const long double want = expl(static_cast<long double>(v));
    EXPECT_LE(std::fabs(static_cast<long double>(portable_exp(v)) - want),
              static_cast<long double>(std::numeric_limits<double>::denorm_min()))
        << v;
  }
}

TEST(PortableMath, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(portable_exp(0.0), 1.0);
  EXPECT_EQ(portable_exp(-0.0), 1.0);
  // fdlibm's own value (Java's StrictMath.exp(1.0), 0.68 ulp off); glibc
  // rounds correctly to 2.7182818284590451.
  EXPECT_EQ(portable_exp(1.0), 2.7182818284590455);
  EXPECT_EQ(portable_exp(-inf), 0.0);
  EXPECT_EQ(portable_exp(inf), inf);
  EXPECT_EQ(portable_exp(709.79), inf);
  EXPECT_EQ(portable_exp(1e300), inf);
  EXPECT_EQ(portable_exp(-745.2), 0.0);
  EXPECT_EQ(portable_exp(-1e300), 0.0);
  EXPECT_GT(portable_exp(-745.1), 0.0);
  EXPECT_EQ(portable_exp(709.78), std::exp(709.78));
  EXPECT_TRUE(std::isnan(portable_exp(nan)));

  double s, c;
  portable_sincos(0.0, s, c);
  EXPECT_EQ(bits(s), bits(0.0));
  EXPECT_EQ(c, 1.0);
  portable_sincos(-0.0, s, c);
  EXPECT_EQ(bits(s), bits(-0.0));  // sin keeps the sign of zero
  EXPECT_EQ(c, 1.0);
  for (double v : {inf, -inf, nan}) {
    portable_sincos(v, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << v;
  }
  // Beyond the reduction's range: the C library's values.
  for (double v : {1e7, -3e9, 1e300}) {
    portable_sincos(v, s, c);
    EXPECT_EQ(s, std::sin(v)) << v;
    EXPECT_EQ(c, std::cos(v)) << v;
  }
  // Each quadrant's signs.
  for (int q = -8; q <= 8; ++q) {
    const double v = q * M_PI_2 + 0.3;
    portable_sincos(v, s, c);
    EXPECT_NEAR(s, std::sin(v), 1e-15) << q;
    EXPECT_NEAR(c, std::cos(v), 1e-15) << q;
  }
}

TEST(PortableMath, ArraysGiveTheScalarBitsAtEveryWidth) {
  std::vector<double> x = angles(1000, 10.0, 4);
  x[5] = 1e9;  // the library fallback inside a block
  x[6] = std::numeric_limits<double>::quiet_NaN();
  x[7] = -0.0;
  for (std::size_t n : {0, 1, 7, 8, 9, 23, 1000}) {
    for (detail::VectorWidth width :
         {detail::VectorWidth::kBaseline, detail::VectorWidth::kAvx2, detail::VectorWidth::kAvx512}) {
      std::vector<double> s(n), c(n), e(n);
      detail::portable_sincos_width(x.data(), n, s.data(), c.data(), width);
      detail::portable_exp_width(x.data(), n, e.data(), width);
      for (std::size_t i = 0; i < n; ++i) {
        double ss, cc;
        portable_sincos(x[i], ss, cc);
        ASSERT_EQ(bits(s[i]), bits(ss)) << n << " " << i << " width " << static_cast<int>(width);
        ASSERT_EQ(bits(c[i]), bits(cc)) << n << " " << i << " width " << static_cast<int>(width);
        ASSERT_EQ(bits(e[i]), bits(portable_exp(x[i]))) << n << " " << i << " width " << static_cast<int>(width);
      }
    }
  }
  // In place, and through the CPU's choice.
  std::vector<double> e(x.begin(), x.begin() + 100), s(100), c(100);
  portable_exp(e.data(), e.size(), e.data());
  portable_sincos(x.data(), 100, s.data(), c.data());
  for (std::size_t i = 0; i < 100; ++i) {
    ASSERT_EQ(bits(e[i]), bits(portable_exp(x[i]))) << i;
    double ss, cc;
    portable_sincos(x[i], ss, cc);
    ASSERT_EQ(bits(s[i]), bits(ss)) << i;
  }
  if (detail::widest_vector_width() != detail::VectorWidth::kAvx512)
    GTEST_SKIP() << "no AVX-512 here: the widest forms ran narrower";
}

}  // namespace
}  // namespace world
