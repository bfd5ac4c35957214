#pragma once
// The ROS 1 bag player: sensor_msgs/LaserScan on one topic, odometry from a
// nav_msgs/Odometry topic or from /tf (odom -> base_link), the laser's
// mounting pose from /tf (base_link -> the scans' frame) when the bag has it,
// reference poses from a PoseStamped topic when asked, replayed as world::
// measurements ordered by their header stamps (the rules: bag_stream.h,
// shared with the ROS 2 player, ros2_bag_player.h).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/logs/bag_cameras.h"
#include "sim/logs/ros_bag.h"
#include "sim/odometry_faults.h"
#include "sim/source.h"
#include "world/yaml_reader.h"

namespace sim {

enum class RosOdometrySource {
  kAuto,           // the odometry topic when it has messages, /tf otherwise
  kOdometryTopic,  // nav_msgs/Odometry on odometry_topic
  kTf,             // odom_frame -> base_frame transforms on /tf
};

struct RosBagOptions {
  std::string scan_topic = "/base_scan";
  RosOdometrySource odometry = RosOdometrySource::kAuto;
  std::string odometry_topic = "/odom";
  // geometry_msgs/PoseStamped or PoseWithCovarianceStamped as world::GroundTruth;
  // empty: none (ROS 2: the bag's one topic of those types, if any).
  std::string reference_topic;
  // tf frame names, matched with or without tf 1's leading '/'.
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  // Emit an odometry reading interpolated at each scan's stamp just before the
  // scan, as amcl's tf lookup at the scan stamp does (README "ROS 1 bags").
  bool interpolate_odometry = true;
  // Faults injected into the odometry readings of the sorted stream
  // (interpolated ones included; sim/odometry_faults.h), drawn from
  // odometry_faults_seed (dsmcl replay sets it from --seed; not a YAML key).
  OdometryFaultsConfig odometry_faults;
  std::uint64_t odometry_faults_seed = 1;
  // sensor_msgs/Image or CompressedImage topics whose frames join the
  // stream as cameras (world::CameraFrame; the camera id from the topic:
  // camera_id_of_topic); empty: every topic of those types.
  std::vector<std::string> camera_topics;
};

// Strict YAML: keys scan_topic, odometry (auto | topic | tf), odometry_topic,
// reference_topic, odom_frame, base_frame, interpolate_odometry (bool),
// camera_topics (a list of topic names),
// odometry_faults (parse_odometry_faults); keys not given keep `defaults`'.
RosBagOptions load_ros_bag_options(const world::YamlNode& node, const RosBagOptions& defaults = {});

struct RosBagStats {
  std::size_t scans = 0;              // LaserScan messages on scan_topic
  std::size_t odometry = 0;           // odometry readings from the bag
  std::size_t odometry_interpolated = 0;  // readings added at scan stamps (interpolate_odometry)
  std::size_t tf_messages = 0;        // messages on /tf and /tf_static
  std::size_t reference_poses = 0;    // PoseStamped messages on reference_topic
  bool laser_offset_from_tf = false;  // false: the laser sits at base_frame's origin
  std::size_t record_time_steps_back = 0;  // messages received before the one before them
  std::size_t reordered = 0;               // measurements whose header stamp is older than one before it in the file
  std::size_t odometry_faulty = 0;         // readings odometry_faults changed
  std::size_t odometry_dropped = 0;        // readings odometry_faults' gaps removed
  std::size_t images = 0;                  // camera frames (Image and CompressedImage messages on camera topics)
  RosBagChunkCounts chunks;
};

// The odometry pose at `stamp` between readings a and b (a.stamp < b.stamp):
// linear in x and y, along the shorter arc in theta, as tf interpolates.
world::OdometryReading interpolate_odometry(const world::OdometryReading& a, const world::OdometryReading& b,
                                            double stamp);

class RosBagPlayer : public MeasurementSource {
 public:
  // Reads and decodes the whole bag now. Throws world::InputError for a bad
  // bag, a scan topic with no LaserScan messages, a message that does not
  // decode, or no odometry from the chosen source.
  explicit RosBagPlayer(const std::string& path, const RosBagOptions& options = {});

  std::optional<world::Measurement> next() override;
  std::string description() const override;

  const RosBagStats& stats() const { return stats_; }
  // The laser in the robot (base) frame, also in every LaserScan's sensor_pose.
  const world::Pose2& laser_offset() const { return laser_offset_; }
  // Every measurement in stream order (what next() returns one by one;
  // camera frames here without their pixels, which next() decodes).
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
  std::string path_, scan_topic_;
  std::unique_ptr<RosBag> bag_;  // the frames' messages
  RosBagStats stats_;
  world::Pose2 laser_offset_;
  std::vector<world::Measurement> stream_;
  BagFrames frames_;
  std::size_t cursor_ = 0;
};

}  // namespace sim
