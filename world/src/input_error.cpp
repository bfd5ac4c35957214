#include "world/input_error.h"

#include <utility>

namespace world {

std::string one_line(const std::string& text) {
  static const char kHex[] = "0123456789abcdef";
  std::string s;
  s.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      s += c;
    } else {
      s += "\\x";
      s += kHex[u >> 4];
      s += kHex[u & 0xf];
    }
  }
  return s;
}

namespace {

std::string format(const std::string& file, int line, const std::string& key, const std::string& expected) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key.empty()) s += "'" + key + "': ";
  return one_line(s + expected);
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string what_expected)
    : std::runtime_error(format(file, line, key, what_expected)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      expected_(std::move(what_expected)) {}

}  // namespace world
