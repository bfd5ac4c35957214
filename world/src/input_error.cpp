#include "world/input_error.h"

#include <utility>

namespace world {
namespace {

std::string format(const std::string& file, int line, const std::string& key, const std::string& expected) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  s += ": ";
  if (!key.empty()) s += "'" + key + "': ";
  return s + expected;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string key, std::string what_expected)
    : std::runtime_error(format(file, line, key, what_expected)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      expected_(std::move(what_expected)) {}

}  // namespace world
