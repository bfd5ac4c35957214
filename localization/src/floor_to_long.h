#pragma once
// static_cast<long>(std::floor(v)), without the call into libm that
// std::floor is on baseline x86-64 (no SSE4.1 rounding instruction):
// truncation, one step down for a negative fraction. The same value for
// every |v| < 2^63 (doubles past 2^52 are whole numbers, so the compare is
// exact); beyond, and for NaN, both give the conversion's LONG_MIN. Used
// per particle by KLD's bins.

#include <limits>

namespace localization {

inline long floor_to_long(double v) {
  const long t = static_cast<long>(v);
  return static_cast<double>(t) > v && t != std::numeric_limits<long>::min() ? t - 1 : t;
}

}  // namespace localization
