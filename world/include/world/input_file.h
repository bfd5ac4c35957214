#pragma once
// Reading a file the user named (a scenario, a world, a map, a log), at the
// boundary: a missing file, a folder where a file was expected, an
// unreadable file and a read error are each a world::InputError naming the
// path and `what` was expected ("a YAML file", "a CARMEN log", ...).

#include <string>

namespace world {

// Checks `path` names a readable regular file (or a pipe: /dev/stdin, a FIFO); throws InputError otherwise.
void check_input_file(const std::string& path, const std::string& what);
// The whole file's bytes, after check_input_file.
std::string read_input_file(const std::string& path, const std::string& what);

}  // namespace world
