// Our MCAP reader on handmade files (mcap_writer.h): records, chunks,
// CRCs, the summary checked, log-time order; and each kind of damage a
// one-line error naming the record. The reference writer's files:
// tests/oracles (ctest label node).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_of.h"
#include "log_test_files.h"
#include "mcap_writer.h"
#include "sim/logs/crc32.h"
#include "sim/logs/mcap_reader.h"
#include "world/input_error.h"

namespace {

using namespace mcap_test;
using testing_util::input_error_of;

const std::vector<Channel> kChannels = {{1, "/scan", "sensor_msgs/msg/LaserScan"}, {2, "/tf", "tf2_msgs/msg/TFMessage"}};

// Two chunks; the second holds a message logged before the first chunk's last.
std::vector<std::vector<Message>> two_chunks() {
  return {{{1, 100, "aaaa"}, {2, 300, "bbbb"}, {1, 300, "cccc"}}, {{2, 200, "dddd"}, {1, 400, "eeee"}}};
}

std::string texts(const sim::McapFile& f) {
  std::string s;
  for (const auto& m : f.messages()) s += m.data.substr(0, 1);
  return s;
}

TEST(Crc32, CheckValue) {
  // The CRC-32 check value of the catalogue (and of zlib's crc32).
  EXPECT_EQ(sim::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(sim::crc32("6789", 4, sim::crc32("12345", 5)), 0xCBF43926u);
}

TEST(McapReader, MessagesInLogTimeOrderTiesInFileOrder) {
  for (const char* compression : {"", "zstd", "lz4"}) {
    Options o;
    o.compression = compression;
    const sim::McapFile f = sim::McapFile::read_bytes(make_mcap(kChannels, two_chunks(), o), "t.mcap");
    SCOPED_TRACE(compression);
    EXPECT_EQ(texts(f), "adbce");
    EXPECT_EQ(f.profile(), "ros2");
    EXPECT_TRUE(f.has_summary());
    ASSERT_EQ(f.channels().size(), 2u);
    EXPECT_EQ(f.channels().at(2).topic, "/tf");
    EXPECT_EQ(f.channels().at(2).metadata.count("offered_qos_profiles"), 1u);
    ASSERT_NE(f.schema_of(f.channels().at(1)), nullptr);
    EXPECT_EQ(f.schema_of(f.channels().at(1))->name, "sensor_msgs/msg/LaserScan");
    EXPECT_EQ(f.messages()[1].log_time, 200u);
    EXPECT_EQ(f.chunks().uncompressed + f.chunks().zstd + f.chunks().lz4, 2u);
  }
}

TEST(McapReader, WithoutSummaryOrCrcsReadsTheSame) {
  Options o;
  o.summary = false;
  o.chunk_crc = false;
  const sim::McapFile f = sim::McapFile::read_bytes(make_mcap(kChannels, two_chunks(), o), "t.mcap");
  EXPECT_FALSE(f.has_summary());
  EXPECT_EQ(texts(f), "adbce");
}

TEST(McapReader, RefusesOtherFiles) {
  EXPECT_THAT(input_error_of([] { sim::McapFile::read_bytes("#ROSBAG V2.0\n", "t.mcap"); }),
              testing::HasSubstr("t.mcap: expected an MCAP file"));
  EXPECT_THAT(input_error_of([] { sim::McapFile::read_bytes("\x89MCAP1\r\n", "t.mcap"); }),
              testing::HasSubstr("major version 0"));
}

TEST(McapReader, TruncatedAnywhereIsAnErrorNamingTheOffset) {
  const std::string whole = make_mcap(kChannels, two_chunks());
  for (std::size_t n : {std::size_t{8}, std::size_t{20}, whole.size() / 2, whole.size() - 8, whole.size() - 1}) {
    SCOPED_TRACE(n);
    const std::string e = input_error_of([&] { sim::McapFile::read_bytes(whole.substr(0, n), "t.mcap"); });
    EXPECT_THAT(e, testing::HasSubstr("t.mcap: 'o"));  // 'offset N' or 'opcode 0x.. at offset N'
    EXPECT_THAT(e, testing::AnyOf(testing::HasSubstr("truncated"), testing::HasSubstr("closing magic")));
  }
}

TEST(McapReader, BadChunkCrcNamesTheChunk) {
  Options o;
  o.corrupt_chunk_crc = 1;
  const std::string e = input_error_of([&] { sim::McapFile::read_bytes(make_mcap(kChannels, two_chunks(), o), "t.mcap"); });
  EXPECT_THAT(e, testing::HasSubstr("'opcode 0x06 at offset "));
  EXPECT_THAT(e, testing::HasSubstr("uncompressed CRC32"));
}

TEST(McapReader, ChunkLengthPastItsRecord) {
  Options o;
  o.chunk_size_delta = 1000;
  const std::string e = input_error_of([&] { sim::McapFile::read_bytes(make_mcap(kChannels, two_chunks(), o), "t.mcap"); });
  EXPECT_THAT(e, testing::HasSubstr("opcode 0x06"));
  EXPECT_THAT(e, testing::HasSubstr("the chunk's records within its record"));
}

TEST(McapReader, UnknownCompression) {
  Options o;
  o.compression = "brotli";
  const std::string e = input_error_of([&] { sim::McapFile::read_bytes(make_mcap(kChannels, two_chunks(), o), "t.mcap"); });
  EXPECT_THAT(e, testing::HasSubstr("chunk compression '' (none), 'zstd' or 'lz4', got 'brotli'"));
}

TEST(McapReader, AFlippedByteInTheDataSectionFailsItsCrc) {
  Options o;
  o.compression = "";
  o.chunk_crc = false;  // only the data section's CRC can see it
  std::string file = make_mcap(kChannels, two_chunks(), o);
  const std::size_t at = file.find("cccc");
  ASSERT_NE(at, std::string::npos);
  file[at] = 'x';
  EXPECT_THAT(input_error_of([&] { sim::McapFile::read_bytes(file, "t.mcap"); }),
              testing::HasSubstr("data section's CRC32"));
}

// A writer without chunks puts messages straight into the data section.
TEST(McapReader, MessagesOutsideChunks) {
  std::string f = "\x89MCAP0\r\n" + record(0x01, str("ros2") + str("t"));
  f += schema_record(kChannels[0]) + channel_record(kChannels[0]);
  f += message_record({1, 20, "late"}, 0) + message_record({1, 10, "early"}, 1);
  f += record(0x0F, Bytes().put(sim::crc32(f.data(), f.size())).str());
  f += record(0x02, Bytes().put<std::uint64_t>(0).put<std::uint64_t>(0).put<std::uint32_t>(0).str()) + "\x89MCAP0\r\n";
  const sim::McapFile file = sim::McapFile::read_bytes(f, "t.mcap");
  ASSERT_EQ(file.messages().size(), 2u);
  EXPECT_EQ(file.messages()[0].data, "early");
  EXPECT_EQ(file.messages()[1].sequence, 0u);
  EXPECT_EQ(file.chunks().uncompressed + file.chunks().zstd + file.chunks().lz4, 0u);
}

TEST(McapReader, AMessageOnAnUnknownChannel) {
  const std::string e = input_error_of(
      [] { sim::McapFile::read_bytes(make_mcap({kChannels[0]}, {{{1, 1, "a"}, {7, 2, "b"}}}), "t.mcap"); });
  EXPECT_THAT(e, testing::HasSubstr("a Channel record for channel id 7 before its messages"));
}

TEST(McapReader, SkipsPrivateRecords) {
  std::string file = make_mcap(kChannels, two_chunks(), Options{"", true, false});
  // A private record (opcode 0x80) right after the header: readers skip it, but
  // the data section's CRC then no longer matches, so the file says 0 (none).
  const std::size_t after_header = 8 + 9 + 8 + 15;
  file.insert(after_header, record(0x80, "private"));
  const std::size_t data_end = file.rfind(std::string("\x0f\x04\0\0\0\0\0\0\0", 9));
  ASSERT_NE(data_end, std::string::npos);
  file.replace(data_end + 9, 4, std::string(4, '\0'));
  EXPECT_EQ(texts(sim::McapFile::read_bytes(file, "t.mcap")), "adbce");
}

}  // namespace

// Messages left in the file (McapReadOptions::leave_in_file) read back by
// payload() as the whole read has them: chunks of every compression, read
// out of order (each chunk decompressed again), and the data section.
TEST(McapReader, MessagesLeftInTheFileReadBackTheSame) {
  sim::McapReadOptions leave;
  leave.leave_in_file = [](const sim::McapChannel& c, const sim::McapSchema* s) {
    return c.topic == "/tf" && s && s->name == "tf2_msgs/msg/TFMessage";
  };
  for (const std::string compression : {"", "zstd", "lz4"}) {
    Options o;
    o.compression = compression;
    const std::string bytes = make_mcap(kChannels, two_chunks(), o);
    const sim::McapFile whole = sim::McapFile::read_bytes(bytes, "t.mcap");
    const sim::McapFile left = sim::McapFile::read_bytes(bytes, "t.mcap", leave);
    ASSERT_EQ(left.messages().size(), whole.messages().size());
    std::size_t in_file = 0;
    for (std::size_t i = left.messages().size(); i-- > 0;) {  // backwards: chunks in turn
      const sim::McapMessage& m = left.messages()[i];
      EXPECT_EQ(m.in_file, m.channel == 2) << compression;
      if (m.in_file) EXPECT_TRUE(m.data.empty());
      EXPECT_EQ(left.payload(m), whole.messages()[i].data) << compression << " message " << i;
      in_file += m.in_file;
    }
    EXPECT_GT(in_file, 0u);
  }
  std::string f = "\x89MCAP0\r\n" + record(0x01, str("ros2") + str("t"));
  f += schema_record(kChannels[1]) + channel_record(kChannels[1]);
  f += message_record({2, 20, "late"}, 0) + message_record({2, 10, "early"}, 1);
  f += record(0x0F, Bytes().put(sim::crc32(f.data(), f.size())).str());
  f += record(0x02, Bytes().put<std::uint64_t>(0).put<std::uint64_t>(0).put<std::uint32_t>(0).str()) + "\x89MCAP0\r\n";
  const sim::McapFile outside = sim::McapFile::read_bytes(f, "t.mcap", leave);
  ASSERT_EQ(outside.messages().size(), 2u);
  EXPECT_TRUE(outside.messages()[0].in_file);
  EXPECT_EQ(outside.payload(outside.messages()[0]), "early");
  EXPECT_EQ(outside.payload(outside.messages()[1]), "late");
}

// A file on disk is mapped, not read: the same messages as from its bytes.
TEST(McapReader, AMappedFileReadsAsItsBytes) {
  logs_test::TempDir dir;
  Options o;
  const std::string bytes = make_mcap(kChannels, two_chunks(), o);
  const sim::McapFile mapped = sim::McapFile::read_file(dir.write("t.mcap", bytes));
  const sim::McapFile copied = sim::McapFile::read_bytes(bytes, "t.mcap");
  ASSERT_EQ(mapped.messages().size(), copied.messages().size());
  for (std::size_t i = 0; i < mapped.messages().size(); ++i) EXPECT_EQ(mapped.messages()[i].data, copied.messages()[i].data);
}

// The CRC-32 of the check string (zlib's, ISO-HDLC: 0xCBF43926), whole, in
// pieces of every length around the 8-byte step, and continued.
TEST(McapReader, Crc32OfTheCheckString) {
  const std::string check = "123456789";
  EXPECT_EQ(sim::crc32(check.data(), check.size()), 0xCBF43926u);
  for (std::size_t cut = 0; cut <= check.size(); ++cut)
    EXPECT_EQ(sim::crc32(check.data() + cut, check.size() - cut, sim::crc32(check.data(), cut)), 0xCBF43926u) << cut;
  // A long buffer: eight bytes a step equals a byte at a time.
  std::string long_text;
  for (int i = 0; i < 1000; ++i) long_text += static_cast<char>((i * 131) % 251);
  std::uint32_t bytewise = 0;
  for (char c : long_text) bytewise = sim::crc32(&c, 1, bytewise);
  EXPECT_EQ(sim::crc32(long_text.data(), long_text.size()), bytewise);
}
