#pragma once
// A reader of ROS 1 bag files, format 2.0 (http://wiki.ros.org/Bags/Format/2.0),
// of our own: records, connections and chunks (uncompressed, bz2, lz4), read
// in file order without the index, so an unindexed bag (a recording cut
// short) still reads. Messages stay serialized; ros_messages.h decodes the
// few fixed layouts we use. No ROS installation needed (DEPENDENCIES.md).

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/logs/decompress.h"

namespace sim {

struct RosBagConnection {
  std::uint32_t id = 0;
  std::string topic;
  std::string type;    // e.g. "sensor_msgs/LaserScan"
  std::string md5sum;
  std::string callerid;  // the publishing node, when recorded
};

struct RosBagMessage {
  std::uint32_t connection = 0;
  double record_time = 0.0;  // seconds since the epoch, when the recorder received it
  std::string data;          // the serialized message
};

struct RosBagChunkCounts {
  std::size_t uncompressed = 0;
  std::size_t bz2 = 0;
  std::size_t lz4 = 0;
};

class RosBag {
 public:
  // Throws world::InputError (file, byte offset as the key, what was
  // expected) for a missing file, another format or version, a truncated or
  // malformed record, an unknown compression or a chunk that fails to decompress.
  static RosBag read_file(const std::string& path);
  // The same from bytes in memory; `name` stands for the file in messages.
  static RosBag read_bytes(const std::string& bytes, const std::string& name);

  const std::map<std::uint32_t, RosBagConnection>& connections() const { return connections_; }
  const std::vector<RosBagMessage>& messages() const { return messages_; }  // file order
  const RosBagChunkCounts& chunks() const { return chunks_; }
  // The connection of a message; throws world::InputError for an unknown id.
  const RosBagConnection& connection_of(const RosBagMessage& message) const;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::map<std::uint32_t, RosBagConnection> connections_;
  std::vector<RosBagMessage> messages_;
  RosBagChunkCounts chunks_;
  friend class RosBagParser;
};

}  // namespace sim
