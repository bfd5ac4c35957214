#pragma once
// What the ROS 1 and ROS 2 bag players share: a bag's messages (topic, type,
// serialized bytes, in the order the bag holds them) to the stream of
// world:: measurements, by one set of rules (docs/log-formats.md, "ROS 1
// bags", "ROS 2 bags"): scans, odometry from a topic or tf, the laser's
// mounting from tf, reference poses, header stamps sorted, odometry at the
// scan stamps, injected faults.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/logs/ros_bag_player.h"
#include "sim/logs/bag_cameras.h"
#include "sim/logs/ros_messages.h"

namespace sim {

struct BagMessageRef {
  const std::string* topic;
  const std::string* type;  // ROS 1 "sensor_msgs/LaserScan" or ROS 2 "sensor_msgs/msg/LaserScan"
  const std::string* data;
  double record_time;       // seconds: when the recorder received it
  // For a message left in its file (camera images): what reads its bytes; data is then empty.
  std::function<std::string()> load = {};
};

struct BagStream {
  // Camera frames without pixels (an empty image): frames[k] holds the k-th one's.
  std::vector<world::Measurement> stream;
  std::vector<BagFrame> frames;
  std::vector<BagCamera> cameras;
  RosBagStats stats;
  world::Pose2 laser_offset;
  std::string scan_topic, odometry_topic, reference_topic;  // as used; empty: none
};

// `by_type` (ROS 2): an empty scan_topic, odometry_topic or reference_topic
// option means the bag's one topic of that type (several: an error naming
// them; no odometry topic: tf; no pose topic: no reference poses). Without
// it (ROS 1) the topics are the options' names, and an empty
// reference_topic means none. Throws world::InputError naming `path`.
BagStream build_bag_stream(const std::vector<BagMessageRef>& messages, MessageEncoding encoding,
                           const RosBagOptions& options, const std::string& path, bool by_type);

// "sensor_msgs/LaserScan" in either spelling (ROS 2 adds "/msg/").
bool is_ros_type(const std::string& type, const std::string& package, const std::string& name);

}  // namespace sim
