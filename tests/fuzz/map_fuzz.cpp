// Fuzz target: the map_server reader (YAML + image, PGM or PNG through
// OpenCV's decoders). The input is the YAML, a NUL byte, then the image's
// bytes, written as map.yaml and map.pgm; no NUL: all of it is the image,
// under a fixed YAML.

#include <cstring>

#include "fuzz_input.h"
#include "world/input_error.h"
#include "world/map_server.h"

int fuzz_map(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("map");
  const std::string bytes = fuzz::bytes_of(data, size);
  const std::size_t nul = bytes.find('\0');
  const std::string yaml = nul == std::string::npos ? "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                                                     : bytes.substr(0, nul);
  dir.write("map.pgm", nul == std::string::npos ? bytes : bytes.substr(nul + 1));
  const std::string path = dir.write("map.yaml", yaml);
  try {
    world::load_map_server(path);
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_map)
