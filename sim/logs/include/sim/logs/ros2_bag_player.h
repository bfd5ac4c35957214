#pragma once
// The ROS 2 bag player (MCAP, SQLite3 or a bag folder: ros2_bag.h): the
// same measurements by the same rules as the ROS 1 player (bag_stream.h),
// from CDR messages: sensor_msgs/msg/LaserScan, odometry from
// nav_msgs/msg/Odometry or /tf (tf2_msgs/msg/TFMessage, odom -> base_link),
// the laser's mounting from /tf or /tf_static, reference poses from
// geometry_msgs/msg/PoseStamped or PoseWithCovarianceStamped, camera frames
// from sensor_msgs/msg/Image and CompressedImage (bag_cameras.h). Topics are
// picked by type when the bag has one of each; the options name them
// otherwise (dsmcl replay --topic scan=NAME).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/logs/bag_cameras.h"
#include "sim/logs/ros2_bag.h"
#include "sim/logs/ros_bag_player.h"

namespace sim {

// The ROS 1 player's options, with the topics empty: picked by type.
struct Ros2BagOptions : RosBagOptions {
  Ros2BagOptions() {
    scan_topic.clear();
    odometry_topic.clear();
  }
};

// Strict YAML, the keys of load_ros_bag_options.
Ros2BagOptions load_ros2_bag_options(const world::YamlNode& node);

class Ros2BagPlayer : public MeasurementSource {
 public:
  // Reads and decodes the whole bag now. Throws world::InputError for a bad
  // bag, topics that cannot be picked, messages that are not CDR or do not
  // decode, or no scans or odometry.
  explicit Ros2BagPlayer(const std::string& path, const Ros2BagOptions& options = {});

  std::optional<world::Measurement> next() override;
  std::string description() const override;

  const RosBagStats& stats() const { return stats_; }
  const McapChunkCounts& chunks() const { return chunks_; }
  const world::Pose2& laser_offset() const { return laser_offset_; }
  // The topics used (empty: none; odometry: empty when it came from /tf).
  const std::string& scan_topic() const { return scan_topic_; }
  const std::string& odometry_topic() const { return odometry_topic_; }
  const std::string& reference_topic() const { return reference_topic_; }
  // Camera frames here without their pixels, which next() decodes.
  const std::vector<world::Measurement>& measurements() const { return stream_; }
  void rewind() {
    cursor_ = 0;
    frames_.rewind();
  }
  // The bag's cameras (its image topics).
  const std::vector<BagCamera>& cameras() const { return frames_.cameras(); }
  // Off: next() leaves the camera frames out (nothing would look at them).
  void set_decode_images(bool on) { frames_.set_decode(on); }

 private:
  std::string path_, scan_topic_, odometry_topic_, reference_topic_;
  std::unique_ptr<Ros2Bag> bag_;  // the frames' messages
  RosBagStats stats_;
  McapChunkCounts chunks_;
  world::Pose2 laser_offset_;
  std::vector<world::Measurement> stream_;
  BagFrames frames_;
  std::size_t cursor_ = 0;
};

}  // namespace sim
