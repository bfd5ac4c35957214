// Fuzz target: the scenario loader (with the world geometry loader, which a
// scenario's world: {file: ...} uses and `dsmcl world --world` calls on its
// own). The input is one YAML file, loaded both ways.

#include "fuzz_input.h"
#include "scenarios/scenario.h"
#include "world/geometry.h"
#include "world/input_error.h"

int fuzz_scenario(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("scenario");
  const std::string path = dir.write("scenario.yaml", fuzz::bytes_of(data, size));
  try {
    world::load_world(path);
  } catch (const world::InputError&) {
  }
  try {
    scenarios::load_scenario(path);
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_scenario)
