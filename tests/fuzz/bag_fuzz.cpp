// Fuzz target: the ROS 1 bag reader and player (records, connections,
// chunks: none, bz2, lz4; tf and LaserScan decoding; odometry from tf).

#include "fuzz_input.h"
#include "sim/stream_loop.h"
#include "sim/logs/ros_bag_player.h"
#include "world/input_error.h"

int fuzz_bag(const std::uint8_t* data, std::size_t size) {
  static const fuzz::ScratchDir dir("bag");
  const std::string path = dir.write("input.bag", fuzz::bytes_of(data, size));
  try {
    sim::RosBagPlayer player(path);
    sim::for_each_measurement(player, [](const world::Measurement&) {});
  } catch (const world::InputError&) {
  }
  return 0;
}
DSMCL_FUZZ_ENTRY(fuzz_bag)
