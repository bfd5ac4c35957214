#include "text_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "world/input_error.h"

namespace sim::logs_detail {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) out.emplace_back(line, start, i - start);
  }
  return out;
}

void FieldReader::expect_count_between(std::size_t lo, std::size_t hi, const std::string& layout) const {
  if (fields_.size() < lo || fields_.size() > hi)
    throw world::InputError(file_, line_, fields_.empty() ? "" : fields_[0],
                            "expected " + layout + " (" + std::to_string(lo) +
                                (hi == lo ? "" : "-" + std::to_string(hi)) + " fields), got " +
                                std::to_string(fields_.size()) + " fields");
}

double FieldReader::number(std::size_t index, const std::string& what) const {
  if (index >= fields_.size()) fail(index, what + " (the line ends early)");
  const std::string& s = fields_[index];
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  // ERANGE on underflow (e.g. 8.6e-67 is fine, 1e-400 is a denormal) is not an error; overflow is.
  if (end == s.c_str() || *end != '\0' || (errno == ERANGE && std::abs(v) > 1.0))
    fail(index, what + " as a number, got '" + s + "'");
  return v;
}

double FieldReader::finite(std::size_t index, const std::string& what) const {
  const double v = number(index, what);
  if (!std::isfinite(v)) fail(index, what + " as a finite number, got '" + fields_[index] + "'");
  return v;
}

int FieldReader::count(std::size_t index, const std::string& what) const {
  if (index >= fields_.size()) fail(index, what + " (the line ends early)");
  const std::string& s = fields_[index];
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || errno == ERANGE || v < 0 || v > 1000000)
    fail(index, what + " as a whole number in [0, 1000000], got '" + s + "'");
  return static_cast<int>(v);
}

const std::string& FieldReader::text(std::size_t index, const std::string& what) const {
  if (index >= fields_.size()) fail(index, what + " (the line ends early)");
  return fields_[index];
}

void FieldReader::fail(std::size_t index, const std::string& expected) const {
  throw world::InputError(file_, line_, fields_.empty() ? "" : fields_[0],
                          "field " + std::to_string(index + 1) + ": expected " + expected);
}

}  // namespace sim::logs_detail
