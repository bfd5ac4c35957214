// Fuzz target: the ROS 2 MCAP reader and player (records, chunks: none,
// zstd, lz4; CRCs; the summary; CDR scans and tf; topics by type), and the
// listing from the summary and message indexes alone (--list).

#include "fuzz_input.h"
#include "sim/logs/mcap_summary.h"
#include "sim/logs/ros2_bag_player.h"
#include "sim/stream_loop.h"
#include "world/input_error.h"

int fuzz_mcap(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("mcap");
  const std::string path = dir.write("input.mcap", fuzz::bytes_of(data, size));
  try {
    sim::read_mcap_summary(path);
  } catch (const world::InputError&) {
  }
  try {
    sim::Ros2BagPlayer player(path);
    sim::for_each_measurement(player, [](const world::Measurement&) {});
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_mcap)
