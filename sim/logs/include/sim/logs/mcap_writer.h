#pragma once
// An MCAP writer of our own (https://mcap.dev/spec, major version 0), the
// reader's counterpart (mcap_reader.h), as `ros2 bag record` writes files:
// profile, schemas and channels, messages in chunks (zstd, lz4 or none)
// each followed by its message indexes, Data End with the data section's
// CRC, and a summary (schemas, channels, statistics, chunk indexes, summary
// offsets) with its CRC, so players seek. Every CRC is filled in. For
// issue 29's --record-bag; what to write (the ROS 2 messages) is the
// caller's.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sim {

struct McapWriterOptions {
  std::string profile = "ros2";
  std::string library = "dsmcl";
  std::string compression = "zstd";           // "zstd", "lz4" or "" (none)
  std::size_t chunk_size = 4u << 20;          // uncompressed bytes before a chunk is closed
};

class McapWriter {
 public:
  explicit McapWriter(const McapWriterOptions& options = {});
  // Ids from 1, in the order added.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // Messages in any order; each chunk's start and end times are its messages' extremes.
  void write(std::uint16_t channel, std::uint64_t log_time, std::uint64_t publish_time, const std::string& data);
  // The whole file: the last chunk, Data End, the summary, the footer and the closing magic.
  std::string finish();

 private:
  struct Schema {
    std::uint16_t id;
    std::string name, encoding, data;
  };
  struct Channel {
    std::uint16_t id, schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
  };
  void close_chunk();
  McapWriterOptions options_;
  std::string out_;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<std::string> chunk_indexes_;  // the Chunk Index records, in order
  std::string chunk_;                       // the open chunk's records
  std::map<std::uint16_t, std::string> chunk_message_index_;  // channel -> (log time, offset) entries
  std::uint64_t chunk_start_ = ~0ull, chunk_end_ = 0;
  std::map<std::uint16_t, std::uint64_t> counts_;
  std::uint64_t messages_ = 0, first_time_ = ~0ull, last_time_ = 0;
  std::uint32_t chunks_ = 0, sequence_ = 0;
};

}  // namespace sim
