// Fuzz target: the CARMEN log player (lines to records, the stamp rule, the
// corrected layout, CAMDET / CAMNODET lines), under both corrupt-line policies.

#include "fuzz_input.h"
#include "sim/stream_loop.h"
#include "sim/logs/carmen_log.h"
#include "world/input_error.h"

int fuzz_carmen(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("carmen");
  const std::string path = dir.write("input.log", fuzz::bytes_of(data, size));
  for (const auto policy : {sim::CorruptLinePolicy::kSkip, sim::CorruptLinePolicy::kFatal}) {
    sim::CarmenLogOptions options;
    options.corrupt_lines = policy;
    try {
      sim::CarmenLogPlayer player(path, options);
      sim::for_each_measurement(player, [](const world::Measurement&) {});
    } catch (const world::InputError&) {
    }
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_carmen)
