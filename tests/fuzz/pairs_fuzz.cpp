// Fuzz target: the calibration pairs CSV (`dsmcl calibrate --from-pairs`,
// tools/pairs_csv.h). The input is the file.

#include "fuzz_input.h"
#include "pairs_csv.h"
#include "world/input_error.h"

int fuzz_pairs(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("pairs");
  const std::string path = dir.write("pairs.csv", fuzz::bytes_of(data, size));
  try {
    tools::read_pairs_csv(path);
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_pairs)
