#include "sim/logs/ros_messages.h"

#include <cmath>

#include "message_cursors.h"
#include "message_layouts.h"

namespace sim {

RosLaserScan decode_laser_scan(const std::string& data, const std::string& file, const std::string& where,
                               MessageEncoding e) {
  return read_as(e, data, file, where, [](auto& c) { return read_laser_scan(c); });
}

std::vector<RosTransform> decode_tf_message(const std::string& data, const std::string& file, const std::string& where,
                                            MessageEncoding e) {
  return read_as(e, data, file, where, [](auto& c) { return read_tf_message(c); });
}

RosOdometry decode_odometry(const std::string& data, const std::string& file, const std::string& where,
                            MessageEncoding e) {
  return read_as(e, data, file, where, [](auto& c) { return read_odometry(c); });
}

RosPoseStamped decode_pose_stamped(const std::string& data, const std::string& file, const std::string& where,
                                   bool with_covariance, MessageEncoding e) {
  return read_as(e, data, file, where, [with_covariance](auto& c) { return read_pose_stamped(c, with_covariance); });
}

double yaw_of_quaternion(const Eigen::Vector4d& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

std::string strip_frame_slash(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

}  // namespace sim
