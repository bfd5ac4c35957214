// Damaged input never crashes a reader: seeded random byte changes to a real
// CARMEN log and to handmade bags give a result or a world::InputError,
// nothing else (a cheap stand-in for a fuzzer, same inputs on every run).

#include <gtest/gtest.h>

#include "shared_data.h"

#include <fstream>
#include <random>
#include <sstream>

#include "bag_writer.h"
#include "log_test_files.h"
#include "sim/logs/carmen_log.h"
#include "sim/logs/ros_bag.h"
#include "sim/logs/ros_messages.h"
#include "world/input_error.h"

namespace {

std::string damaged(std::string bytes, std::mt19937_64& rng, int changes) {
  std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
  // Bytes that matter most to a text parser, and any byte at all.
  const std::string special = std::string("\n\0 -.e9xFLASERODOM#", 19);
  std::uniform_int_distribution<int> pick(0, 1), any(0, 255);
  std::uniform_int_distribution<std::size_t> which(0, special.size() - 1);
  for (int i = 0; i < changes; ++i)
    bytes[where(rng)] = pick(rng) ? special[which(rng)] : static_cast<char>(any(rng));
  return bytes;
}

TEST(Robustness, DamagedCarmenLinesAreSkippedOrFatal) {
  DSMCL_REQUIRE_SHARED_FILE(logs_test::shared_data("intel_lab/intel-corrected.log"));
  std::ifstream in(logs_test::shared_data("intel_lab/intel-corrected.log"));
  std::string head, line;
  for (int i = 0; i < 400 && std::getline(in, line); ++i) head += line + "\n";
  const logs_test::TempDir dir;
  std::mt19937_64 rng(6);
  std::size_t corrupt = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::string path = dir.write("d.log", damaged(head, rng, 8));
    try {
      corrupt += sim::CarmenLogPlayer(path).stats().corrupt_lines;
    } catch (const world::InputError&) {
    }
    sim::CarmenLogOptions fatal;
    fatal.corrupt_lines = sim::CorruptLinePolicy::kFatal;
    try {
      sim::CarmenLogPlayer p(path, fatal);
    } catch (const world::InputError& e) {
      EXPECT_EQ(e.file(), path);
    }
  }
  EXPECT_GT(corrupt, 60u);  // the damage was noticed
}

TEST(Robustness, DamagedBagsReadOrFailCleanly) {
  using namespace bag_test;
  const std::vector<Connection> connections = {{0, "/tf", "tf/tfMessage"}, {1, "/base_scan", "sensor_msgs/LaserScan"}};
  const std::vector<std::vector<Message>> chunks = {
      {{0, 1.0, tf_message({{1.0, "odom", "base_link", 1, 2, 0.5}})}, {1, 1.1, laser_scan(1.1, "laser", {1, 2, 3})}},
      {{0, 1.2, tf_message({{1.2, "odom", "base_link", 1, 2, 0.6}})}}};
  std::mt19937_64 rng(7);
  std::size_t failures = 0;
  for (const std::string compression : {"none", "bz2", "lz4"}) {
    const std::string bag = make_bag(connections, chunks, compression);
    // Damage only after the bag header's padding, where the records are.
    const std::string head = bag.substr(0, 4086);
    for (int trial = 0; trial < 150; ++trial) {
      const std::string bytes = head + damaged(bag.substr(4086), rng, 3);
      try {
        const sim::RosBag b = sim::RosBag::read_bytes(bytes, "d.bag");
        for (const auto& m : b.messages()) {
          const sim::RosBagConnection& c = b.connection_of(m);
          if (c.type == "tf/tfMessage") sim::decode_tf_message(m.data, "d.bag", c.topic);
          if (c.type == "sensor_msgs/LaserScan") sim::decode_laser_scan(m.data, "d.bag", c.topic);
        }
      } catch (const world::InputError&) {
        ++failures;
      }
    }
  }
  EXPECT_GT(failures, 150u);
}

}  // namespace
