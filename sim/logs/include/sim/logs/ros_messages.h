#pragma once
// Decoders for the few ROS message layouts the bag players need, from the
// serialized bytes: ROS 1's serialization (little-endian; strings and
// variable arrays prefixed by a uint32 length) or ROS 2's CDR (XCDR1, either
// endianness, after its 4-byte encapsulation header). Each throws
// world::InputError when the bytes do not hold exactly one message of that
// layout (CDR: up to 3 bytes of padding may follow).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace sim {

struct RosHeader {
  std::uint32_t seq = 0;
  double stamp = 0.0;  // seconds since the epoch
  std::string frame_id;
};

// sensor_msgs/LaserScan
struct RosLaserScan {
  RosHeader header;
  float angle_min = 0, angle_max = 0, angle_increment = 0;  // radians
  float time_increment = 0, scan_time = 0;                  // seconds
  float range_min = 0, range_max = 0;                       // metres
  std::vector<float> ranges, intensities;
};

// geometry_msgs/TransformStamped (an element of tf/tfMessage and tf2_msgs/TFMessage)
struct RosTransform {
  RosHeader header;  // header.frame_id is the parent frame
  std::string child_frame_id;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // metres
  Eigen::Vector4d rotation = Eigen::Vector4d(0, 0, 0, 1);  // quaternion x, y, z, w
};

// nav_msgs/Odometry (covariances and twist are read past, not kept)
struct RosOdometry {
  RosHeader header;
  std::string child_frame_id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);  // x, y, z, w
};

// geometry_msgs/PoseStamped and PoseWithCovarianceStamped (covariance read past)
struct RosPoseStamped {
  RosHeader header;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation = Eigen::Vector4d(0, 0, 0, 1);  // x, y, z, w
};

enum class MessageEncoding { kRos1, kCdr };

// `where` (e.g. "message 12 on /base_scan") goes into the error's key.
RosLaserScan decode_laser_scan(const std::string& data, const std::string& file, const std::string& where,
                               MessageEncoding encoding = MessageEncoding::kRos1);
std::vector<RosTransform> decode_tf_message(const std::string& data, const std::string& file, const std::string& where,
                                            MessageEncoding encoding = MessageEncoding::kRos1);
RosOdometry decode_odometry(const std::string& data, const std::string& file, const std::string& where,
                            MessageEncoding encoding = MessageEncoding::kRos1);
RosPoseStamped decode_pose_stamped(const std::string& data, const std::string& file, const std::string& where,
                                   bool with_covariance, MessageEncoding encoding = MessageEncoding::kRos1);

// Rotation about z of a quaternion (x, y, z, w), radians in [-pi, pi]:
// the heading of a 3D orientation projected onto the floor.
double yaw_of_quaternion(const Eigen::Vector4d& xyzw);

// Frame names compared without tf 1's leading '/' ("/odom" == "odom").
std::string strip_frame_slash(const std::string& frame);

}  // namespace sim
