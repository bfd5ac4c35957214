#pragma once
// A reader of MCAP files (https://mcap.dev/spec, major version 0) of our
// own: the data section read record by record, chunks uncompressed, zstd or
// lz4, every CRC the writer filled in checked (chunks, data section,
// summary). The summary section, when there is one, is checked against what
// the data section held (channels, chunk indexes, message counts) but not
// needed: a file written without one reads the same. Messages stay
// serialized (ros_messages.h decodes the ones we use). A file is mapped,
// not read into memory, and read chunk by chunk: a channel whose messages
// are left in the file (McapReadOptions::leave_in_file) keeps only where
// each one is, and payload() reads it again (its chunk decompressed anew),
// so a bag of images needs the memory of one chunk, not of the file.

#include <cstdint>
#include <functional>
#include <memory>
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

// Where a message's bytes are in the file.
struct McapPlace {
  std::uint64_t chunk = 0;   // the chunk record's file offset; 0: in the data section
  std::uint64_t offset = 0;  // of the message's data: in the chunk's uncompressed records, else in the file
  std::uint64_t size = 0;
};

struct McapMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // nanoseconds
  std::uint64_t publish_time = 0;  // nanoseconds
  std::string data;                // empty when left in the file (McapFile::payload reads it)
  bool in_file = false;
  McapPlace place;
};

struct McapReadOptions {
  // Channels whose messages' bytes stay in the file (e.g. by schema name:
  // camera images); null: every message is read into memory.
  std::function<bool(const struct McapChannel&, const struct McapSchema*)> leave_in_file;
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
  static McapFile read_file(const std::string& path, const McapReadOptions& options = {});
  // The same from bytes in memory (kept: payload() reads them); `name`
  // stands for the file in messages.
  static McapFile read_bytes(const std::string& bytes, const std::string& name, const McapReadOptions& options = {});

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
  // A message's bytes: its data, or read from the file where it was left
  // (its chunk decompressed again; the last chunk is kept for the next call).
  std::string payload(const McapMessage& message) const;

 private:
  struct Bytes;  // the file: mapped, or a copy of read_bytes' bytes
  std::shared_ptr<const Bytes> bytes_;
  mutable std::uint64_t cached_chunk_ = 0;
  mutable std::string cached_records_;
  std::string name_, profile_, library_;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::vector<McapMessage> messages_;
  McapChunkCounts chunks_;
  bool has_summary_ = false;
  friend class McapParser;
};

}  // namespace sim
