#pragma once
// A ROS 2 bag as rosbag2 leaves it, in either storage: a bare MCAP file
// (.mcap, mcap_reader.h), an SQLite3 file (.db3: tables topics and
// messages), or a bag folder whose metadata.yaml names its storage
// (storage_identifier mcap | sqlite3) and files (relative_file_paths).
// Messages stay serialized (CDR); no ROS installation needed.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/logs/mcap_reader.h"

namespace sim {

struct Ros2Topic {
  std::string name;
  std::string type;                  // e.g. "sensor_msgs/msg/LaserScan"
  std::string serialization_format;  // "cdr" for every ROS 2 bag
};

struct Ros2Message {
  std::size_t topic = 0;       // index into topics()
  std::uint64_t log_time = 0;  // nanoseconds: when the recorder received it
  std::string data;            // empty when left in its MCAP file (Ros2Bag::payload)
  // Left in the file: which of the bag's MCAP files, and where.
  std::size_t mcap = 0;
  std::optional<McapMessage> in_file;
};

class Ros2Bag {
 public:
  // Throws world::InputError naming the file (and the record, table or key)
  // for a missing or unreadable file, another format, a metadata.yaml
  // without its keys or naming a missing file, or an unknown storage.
  // Messages of the types `leave_in_file` names (e.g. camera images) stay
  // in an MCAP file until payload() reads them (a .db3's are read now).
  static Ros2Bag open(const std::string& path, std::function<bool(const std::string& type)> leave_in_file = {});
  // Whether `path` is one: ends .mcap or .db3, or is a folder with metadata.yaml.
  static bool is_ros2_bag(const std::string& path);

  const std::string& storage() const { return storage_; }   // "mcap" | "sqlite3"
  const std::vector<std::string>& files() const { return files_; }
  const std::vector<Ros2Topic>& topics() const { return topics_; }
  // In log-time order; the same log time in file order (bag files in
  // metadata order).
  const std::vector<Ros2Message>& messages() const { return messages_; }
  const McapChunkCounts& chunks() const { return chunks_; }  // MCAP files' chunks
  // A message's bytes (its data, or read again from its MCAP file).
  std::string payload(const Ros2Message& message) const;

 private:
  void add_mcap(const std::string& file, const std::function<bool(const std::string&)>& leave_in_file);
  void add_sqlite(const std::string& file);
  std::size_t topic_index(const Ros2Topic& topic, const std::string& file);
  std::string storage_;
  std::vector<std::string> files_;
  std::vector<Ros2Topic> topics_;
  std::vector<Ros2Message> messages_;
  McapChunkCounts chunks_;
  std::vector<std::shared_ptr<McapFile>> mcaps_;  // those with messages left in them
};

}  // namespace sim
