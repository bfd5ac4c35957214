#include "world/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "world/input_error.h"

namespace world {

void check_input_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (path.empty()) throw InputError("(empty path)", 0, "", "expected " + what);
  if (!fs::exists(st)) throw InputError(path, 0, "", "no such file (expected " + what + ")");
  if (fs::is_directory(st)) throw InputError(path, 0, "", "is a folder, expected " + what);
  if (!fs::is_regular_file(st) && !fs::is_fifo(st) && !fs::is_character_file(st))
    throw InputError(path, 0, "", "is not a regular file, expected " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", std::string("cannot open: ") + std::strerror(errno) + " (expected " + what + ")");
}

std::string read_input_file(const std::string& path, const std::string& what) {
  check_input_file(path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", std::string("cannot open: ") + std::strerror(errno) + " (expected " + what + ")");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "read error (expected " + what + ")");
  return buffer.str();
}

}  // namespace world
