#include "world/decimal_text.h"

#include <cassert>
#include <charconv>
#include <cmath>

namespace world {

void append_fixed(std::string& out, double value, int decimals) {
  assert(decimals >= 0 && decimals <= 17);
  if (!std::isfinite(value)) return;
  // The longest fixed text of a double: 309 integer digits, a sign, the point and the decimals.
  char text[330];
  const std::to_chars_result r = std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, decimals);
  assert(r.ec == std::errc());
  out.append(text, r.ptr);
}

}  // namespace world
