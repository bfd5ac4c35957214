#pragma once
// The message layouts we decode, written once for both serializations
// (message_cursors.h): field order as in the .msg files of sensor_msgs,
// geometry_msgs, nav_msgs and tf2_msgs, the same in ROS 1 and ROS 2.

#include <vector>

#include "sim/logs/image_messages.h"
#include "sim/logs/ros_messages.h"

namespace sim {

template <class C>
Eigen::Vector3d read_vector3(C& c) {
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = c.template scalar<double>();
  return v;
}

template <class C>
Eigen::Vector4d read_quaternion(C& c) {
  Eigen::Vector4d v;
  for (int i = 0; i < 4; ++i) v[i] = c.template scalar<double>();
  return v;
}

template <class C>
RosLaserScan read_laser_scan(C& c) {
  RosLaserScan s;
  s.header = c.header();
  s.angle_min = c.template scalar<float>();
  s.angle_max = c.template scalar<float>();
  s.angle_increment = c.template scalar<float>();
  s.time_increment = c.template scalar<float>();
  s.scan_time = c.template scalar<float>();
  s.range_min = c.template scalar<float>();
  s.range_max = c.template scalar<float>();
  s.ranges = c.floats();
  s.intensities = c.floats();
  c.expect_end();
  return s;
}

template <class C>
std::vector<RosTransform> read_tf_message(C& c) {
  // A corrupt count must not allocate more than the message could hold.
  const std::uint32_t n = c.template scalar<std::uint32_t>();
  const std::size_t most = c.size() / C::kMinTransformBytes;
  if (n > most) c.fail("at most " + std::to_string(most) + " transforms, got " + std::to_string(n));
  std::vector<RosTransform> out(n);
  for (RosTransform& t : out) {
    t.header = c.header();
    t.child_frame_id = c.text();
    t.translation = read_vector3(c);
    t.rotation = read_quaternion(c);
  }
  c.expect_end();
  return out;
}

template <class C>
RosOdometry read_odometry(C& c) {
  RosOdometry o;
  o.header = c.header();
  o.child_frame_id = c.text();
  o.position = read_vector3(c);
  o.orientation = read_quaternion(c);
  c.skip_doubles(36);     // pose covariance
  c.skip_doubles(6);      // twist: linear, angular
  c.skip_doubles(36);     // twist covariance
  c.expect_end();
  return o;
}

// geometry_msgs/PoseStamped, or PoseWithCovarianceStamped (with_covariance).
template <class C>
RosPoseStamped read_pose_stamped(C& c, bool with_covariance) {
  RosPoseStamped p;
  p.header = c.header();
  p.position = read_vector3(c);
  p.orientation = read_quaternion(c);
  if (with_covariance) c.skip_doubles(36);
  c.expect_end();
  return p;
}

// sensor_msgs/Image
template <class C>
RosImage read_image(C& c) {
  RosImage m;
  m.header = c.header();
  m.height = c.template scalar<std::uint32_t>();
  m.width = c.template scalar<std::uint32_t>();
  m.encoding = c.text();
  m.is_bigendian = c.template scalar<std::uint8_t>();
  m.step = c.template scalar<std::uint32_t>();
  m.data = c.bytes();
  c.expect_end();
  return m;
}

// sensor_msgs/CompressedImage
template <class C>
RosCompressedImage read_compressed_image(C& c) {
  RosCompressedImage m;
  m.header = c.header();
  m.format = c.text();
  m.data = c.bytes();
  c.expect_end();
  return m;
}

// sensor_msgs/CameraInfo (R, P, binning and the region of interest read past)
template <class C>
RosCameraInfo read_camera_info(C& c) {
  RosCameraInfo m;
  m.header = c.header();
  m.height = c.template scalar<std::uint32_t>();
  m.width = c.template scalar<std::uint32_t>();
  m.distortion_model = c.text();
  m.d = c.doubles();
  for (double& v : m.k) v = c.template scalar<double>();
  c.skip_doubles(9);   // r
  c.skip_doubles(12);  // p
  for (int i = 0; i < 6; ++i) c.template scalar<std::uint32_t>();  // binning x, y; roi x, y, height, width
  c.template scalar<std::uint8_t>();                                // roi do_rectify
  c.expect_end();
  return m;
}

}  // namespace sim
