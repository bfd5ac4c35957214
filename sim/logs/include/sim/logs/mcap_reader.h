#pragma once
// A reader of MCAP files (https://mcap.dev/spec, major version 0) of our
// own: the data section read record by record, chunks uncompressed, zstd or
// lz4, every CRC the writer filled in checked (chunks, data section,
// summary). The summary section, when there is one, is checked against what
// the data section held (channels, chunk indexes, message counts) but not
// needed: a file written without one reads the same. Messages stay
// serialized (cdr_messages.h decodes the ones we use).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sim {

struct McapSchema {
  std::uint16_t id = 0;
  std::string name;      // e.g. "sensor_msgs/msg/LaserScan"
  std::string encoding;  // e.g. "ros2msg"
  std::string data;
};

struct McapChannel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  // 0: no schema
  std::string topic;
  std::string message_encoding;  // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

struct McapMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // nanoseconds
  std::uint64_t publish_time = 0;  // nanoseconds
  std::string data;
};

struct McapChunkCounts {
  std::size_t uncompressed = 0;
  std::size_t zstd = 0;
  std::size_t lz4 = 0;
};

class McapFile {
 public:
  // Throws world::InputError (file, "offset N" or "opcode 0xNN at offset N"
  // as the key, what was expected) for a missing file, another format, a
  // truncated file, a record that runs past its end, a CRC that does not
  // match, an unknown compression, a message on an unknown channel, or a
  // summary that disagrees with the data section.
  static McapFile read_file(const std::string& path);
  // The same from bytes in memory; `name` stands for the file in messages.
  static McapFile read_bytes(const std::string& bytes, const std::string& name);

  const std::string& profile() const { return profile_; }  // "ros2" for rosbag2
  const std::string& library() const { return library_; }
  const std::map<std::uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, McapChannel>& channels() const { return channels_; }
  // In log-time order; messages with the same log time in file order.
  const std::vector<McapMessage>& messages() const { return messages_; }
  // The messages moved out (their bytes are not copied again); messages() is empty after.
  std::vector<McapMessage> release_messages() { return std::move(messages_); }
  const McapChunkCounts& chunks() const { return chunks_; }
  bool has_summary() const { return has_summary_; }
  // The schema of a channel; nullptr for schema 0.
  const McapSchema* schema_of(const McapChannel& channel) const;

 private:
  std::string name_, profile_, library_;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::vector<McapMessage> messages_;
  McapChunkCounts chunks_;
  bool has_summary_ = false;
  friend class McapParser;
};

}  // namespace sim
