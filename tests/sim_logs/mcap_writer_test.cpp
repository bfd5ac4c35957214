// Our MCAP writer (sim/logs/mcap_writer.h) read back by our reader, which
// checks every CRC, each message index against its chunk and the summary
// against the data; and listed from its summary alone as from every message.
// (tests/oracles: @mcap/core reads the same files.)

#include <gtest/gtest.h>

#include "log_test_files.h"
#include "sim/logs/bag_info.h"
#include "sim/logs/mcap_reader.h"
#include "sim/logs/mcap_summary.h"
#include "sim/logs/mcap_writer.h"

namespace {

// 500 messages on two channels, out of log-time order now and then, in
// chunks of about 2 kB.
std::string written(const std::string& compression) {
  sim::McapWriterOptions o;
  o.compression = compression;
  o.chunk_size = 2048;
  sim::McapWriter w(o);
  const auto scan = w.add_schema("sensor_msgs/msg/LaserScan", "ros2msg", "float32 angle_min\n");
  const auto pose = w.add_schema("geometry_msgs/msg/PoseStamped", "ros2msg", "std_msgs/Header header\n");
  const auto a = w.add_channel(scan, "/scan", "cdr", {{"offered_qos_profiles", ""}});
  const auto b = w.add_channel(pose, "/pose", "cdr", {{"offered_qos_profiles", "- history: 3\n"}});
  for (std::uint64_t i = 0; i < 500; ++i) {
    const std::uint64_t t = 1000000000ull + 100000000ull * i - (i % 7 == 3 ? 150000000ull : 0);
    w.write(i % 3 == 0 ? b : a, t, t + 5, "message " + std::to_string(i));
  }
  return w.finish();
}

TEST(McapWriter, OurReaderReadsEveryMessageBack) {
  for (const std::string compression : {"zstd", "lz4", ""}) {
    SCOPED_TRACE(compression);
    const sim::McapFile f = sim::McapFile::read_bytes(written(compression), "w.mcap");
    EXPECT_EQ(f.profile(), "ros2");
    EXPECT_TRUE(f.has_summary());
    ASSERT_EQ(f.channels().size(), 2u);
    EXPECT_EQ(f.channels().at(2).topic, "/pose");
    EXPECT_EQ(f.channels().at(2).metadata.at("offered_qos_profiles"), "- history: 3\n");
    EXPECT_EQ(f.schema_of(f.channels().at(1))->name, "sensor_msgs/msg/LaserScan");
    const std::size_t chunks = f.chunks().zstd + f.chunks().lz4 + f.chunks().uncompressed;
    EXPECT_GT(chunks, 5u);
    EXPECT_EQ(compression == "zstd" ? f.chunks().zstd : compression == "lz4" ? f.chunks().lz4 : f.chunks().uncompressed,
              chunks);
    ASSERT_EQ(f.messages().size(), 500u);
    std::size_t on_pose = 0;
    for (std::size_t k = 1; k < f.messages().size(); ++k) EXPECT_LE(f.messages()[k - 1].log_time, f.messages()[k].log_time);
    for (const sim::McapMessage& m : f.messages()) {
      const std::size_t i = std::stoul(m.data.substr(8));
      EXPECT_EQ(m.sequence, i);
      EXPECT_EQ(m.channel, i % 3 == 0 ? 2 : 1);
      EXPECT_EQ(m.publish_time, m.log_time + 5);
      on_pose += m.channel == 2;
    }
    EXPECT_EQ(on_pose, 167u);
  }
}

TEST(McapWriter, ListedFromItsSummaryAsFromEveryMessage) {
  logs_test::TempDir dir;
  const std::string path = dir.write("w.mcap", written("zstd"));
  const auto summary = sim::read_mcap_summary(path);
  ASSERT_TRUE(summary.has_value());
  ASSERT_EQ(summary->size(), 2u);
  EXPECT_EQ(summary->at(1).count, 167u);
  EXPECT_EQ(sim::bag_info(path), sim::bag_info_read_whole(path));
}

}  // namespace
