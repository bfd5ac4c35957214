#include "world/cpu_features.h"

namespace world {

namespace {
#if defined(__x86_64__) && defined(__GNUC__)
bool query_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");
}
bool query_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
}
#else
bool query_avx2() { return false; }
bool query_avx512() { return false; }
#endif
}  // namespace

bool cpu_has_avx2() {
  static const bool has = query_avx2();
  return has;
}

bool cpu_has_avx512() {
  static const bool has = query_avx512();
  return has;
}

}  // namespace world
