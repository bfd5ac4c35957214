#include "world/decimal_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

namespace {

std::string printf_fixed(double v, int decimals) {
  char b[400];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string fixed(double v, int decimals) {
  std::string s;
  world::append_fixed(s, v, decimals);
  return s;
}

TEST(DecimalText, PrintfsDigitsOnRandomValuesOfEveryScale) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> scale(-12, 12);
  for (int i = 0; i < 50000; ++i) {
    // Every bit pattern's value (finite ones), and values of the sizes metrics hold.
    std::uint64_t b = bits(rng);
    double any;
    std::memcpy(&any, &b, sizeof any);
    const double typical = unit(rng) * std::pow(10.0, scale(rng));
    for (int decimals : {0, 2, 4, 6, 9}) {
      if (std::isfinite(any) && std::abs(any) < 1e300) {
        ASSERT_EQ(fixed(any, decimals), printf_fixed(any, decimals)) << any;
      }
      ASSERT_EQ(fixed(typical, decimals), printf_fixed(typical, decimals)) << typical;
    }
  }
}

TEST(DecimalText, TiesGoToEvenAsPrintfs) {
  // Exact binary values whose next digit is a 5 with nothing after it.
  for (double v : {0.5, 1.5, 2.5, -0.5, 0.125, 0.375, 0.0078125, 0.0234375, 1.0000005, 2.4999995, 0.00000050000000000000})
    for (int decimals = 0; decimals <= 9; ++decimals) EXPECT_EQ(fixed(v, decimals), printf_fixed(v, decimals)) << v;
  EXPECT_EQ(fixed(0.0078125, 6), "0.007812");
  EXPECT_EQ(fixed(0.0234375, 6), "0.023438");
}

TEST(DecimalText, SignsZerosAndNonFiniteValues) {
  EXPECT_EQ(fixed(-0.0, 6), "-0.000000");
  EXPECT_EQ(fixed(-1e-9, 6), "-0.000000");
  EXPECT_EQ(fixed(0.0, 2), "0.00");
  EXPECT_EQ(fixed(1e300, 0), printf_fixed(1e300, 0));
  EXPECT_EQ(fixed(std::numeric_limits<double>::max(), 6), printf_fixed(std::numeric_limits<double>::max(), 6));
  EXPECT_EQ(fixed(std::nan(""), 6), "");
  EXPECT_EQ(fixed(HUGE_VAL, 6), "");
  EXPECT_EQ(fixed(-HUGE_VAL, 6), "");
  std::string s = "a,";
  world::append_fixed(s, 1.25, 1);
  EXPECT_EQ(s, "a,1.2");
}

}  // namespace
