#include "sim/logs/ros_messages.h"

#include <cmath>
#include <cstring>

#include "world/input_error.h"

namespace sim {
namespace {

// Reads fields in order and checks that the message is used up exactly.
class Cursor {
 public:
  Cursor(const std::string& data, const std::string& file, const std::string& where)
      : data_(data), file_(file), where_(where) {}

  template <typename T>
  T scalar() {
    need(sizeof(T), "a field");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::uint32_t length() {
    const std::uint32_t n = scalar<std::uint32_t>();
    if (n > data_.size() - pos_) fail("an array or string length within the message, got " + std::to_string(n));
    return n;
  }
  std::string text() {
    const std::uint32_t n = length();
    std::string s(data_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<float> floats() {
    const std::uint32_t n = length();
    need(4ull * n, "the array's floats");
    std::vector<float> v(n);
    if (n > 0) std::memcpy(v.data(), data_.data() + pos_, 4ull * n);
    pos_ += 4ull * n;
    return v;
  }
  void skip(std::size_t bytes) {
    need(bytes, "fixed-size fields");
    pos_ += bytes;
  }
  RosHeader header() {
    RosHeader h;
    h.seq = scalar<std::uint32_t>();
    const std::uint32_t sec = scalar<std::uint32_t>();
    const std::uint32_t nsec = scalar<std::uint32_t>();
    h.stamp = sec + 1e-9 * nsec;
    h.frame_id = text();
    return h;
  }
  Eigen::Vector3d vector3() {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = scalar<double>();
    return v;
  }
  Eigen::Vector4d vector4() {
    Eigen::Vector4d v;
    for (int i = 0; i < 4; ++i) v[i] = scalar<double>();
    return v;
  }
  void expect_end() const {
    if (pos_ != data_.size())
      fail("the message to end after " + std::to_string(pos_) + " bytes, it has " + std::to_string(data_.size()));
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw world::InputError(file_, 0, where_, "expected " + expected + " (a message of another type or layout?)");
  }

 private:
  void need(std::size_t n, const char* what) const {
    if (data_.size() - pos_ < n) fail(std::string(what) + ", but the message ends at byte " + std::to_string(pos_));
  }
  const std::string& data_;
  const std::string& file_;
  const std::string& where_;
  std::size_t pos_ = 0;
};

}  // namespace

RosLaserScan decode_laser_scan(const std::string& data, const std::string& file, const std::string& where) {
  Cursor c(data, file, where);
  RosLaserScan s;
  s.header = c.header();
  s.angle_min = c.scalar<float>();
  s.angle_max = c.scalar<float>();
  s.angle_increment = c.scalar<float>();
  s.time_increment = c.scalar<float>();
  s.scan_time = c.scalar<float>();
  s.range_min = c.scalar<float>();
  s.range_max = c.scalar<float>();
  s.ranges = c.floats();
  s.intensities = c.floats();
  c.expect_end();
  return s;
}

std::vector<RosTransform> decode_tf_message(const std::string& data, const std::string& file, const std::string& where) {
  Cursor c(data, file, where);
  // Each transform takes at least 76 bytes (header 16, child name 4, 7 doubles):
  // a corrupt count must not allocate more than the message could hold.
  const std::uint32_t n = c.length();
  if (n > data.size() / 76) c.fail("at most " + std::to_string(data.size() / 76) + " transforms, got " + std::to_string(n));
  std::vector<RosTransform> out(n);
  for (RosTransform& t : out) {
    t.header = c.header();
    t.child_frame_id = c.text();
    t.translation = c.vector3();
    t.rotation = c.vector4();
  }
  c.expect_end();
  return out;
}

RosOdometry decode_odometry(const std::string& data, const std::string& file, const std::string& where) {
  Cursor c(data, file, where);
  RosOdometry o;
  o.header = c.header();
  o.child_frame_id = c.text();
  o.position = c.vector3();
  o.orientation = c.vector4();
  c.skip(36 * 8);     // pose covariance
  c.skip(6 * 8);      // twist: linear, angular
  c.skip(36 * 8);     // twist covariance
  c.expect_end();
  return o;
}

double yaw_of_quaternion(const Eigen::Vector4d& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

std::string strip_frame_slash(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

}  // namespace sim
