#pragma once
// Handmade ROS 2 messages in CDR (XCDR1) for the readers' tests: the
// 4-byte encapsulation header, then each primitive aligned to its size
// from the end of that header, strings with their NUL; little- or
// big-endian. The same messages as bag_writer.h's ROS 1 ones.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "bag_writer.h"

namespace cdr_test {

class Cdr {
 public:
  explicit Cdr(bool big_endian = false) : be_(big_endian) { s_ = std::string("\0", 1) + (be_ ? '\0' : '\1') + std::string(2, '\0'); }
  template <typename T>
  Cdr& put(T v) {
    align(sizeof(T));
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (be_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    s_.append(b, sizeof(T));
    return *this;
  }
  Cdr& text(const std::string& t) {
    put<std::uint32_t>(static_cast<std::uint32_t>(t.size() + 1));
    s_ += t;
    s_ += '\0';
    return *this;
  }
  Cdr& header(double stamp, const std::string& frame) {
    const auto sec = static_cast<std::int32_t>(std::floor(stamp));
    put(sec).put(static_cast<std::uint32_t>((stamp - sec) * 1e9 + 0.5));
    return text(frame);
  }
  Cdr& raw(const std::string& bytes) {
    s_ += bytes;
    return *this;
  }
  const std::string& str() const { return s_; }

 private:
  void align(std::size_t n) {
    while ((s_.size() - 4) % n != 0) s_ += '\0';
  }
  bool be_;
  std::string s_;
};

inline std::string laser_scan(double stamp, const std::string& frame, const std::vector<float>& ranges,
                              bool big_endian = false, float angle_min = -1.0f, float increment = 0.5f,
                              float range_min = 0.1f, float range_max = 5.0f) {
  Cdr c(big_endian);
  c.header(stamp, frame).put(angle_min).put(angle_min + increment * (ranges.size() - 1)).put(increment);
  c.put(0.0f).put(0.1f).put(range_min).put(range_max);
  c.put<std::uint32_t>(static_cast<std::uint32_t>(ranges.size()));
  for (float r : ranges) c.put(r);
  c.put<std::uint32_t>(0);  // no intensities
  return c.str();
}

inline std::string tf_message(const std::vector<bag_test::Transform>& transforms, bool big_endian = false) {
  Cdr c(big_endian);
  c.put<std::uint32_t>(static_cast<std::uint32_t>(transforms.size()));
  for (const bag_test::Transform& t : transforms) {
    c.header(t.stamp, t.parent).text(t.child);
    c.put(t.x).put(t.y).put(0.0);
    c.put(0.0).put(0.0).put(std::sin(t.yaw / 2)).put(std::cos(t.yaw / 2));
  }
  return c.str();
}

inline std::string odometry(double stamp, double x, double y, double yaw, bool big_endian = false) {
  Cdr c(big_endian);
  c.header(stamp, "odom").text("base_link");
  c.put(x).put(y).put(0.0).put(0.0).put(0.0).put(std::sin(yaw / 2)).put(std::cos(yaw / 2));
  for (int i = 0; i < 36 + 6 + 36; ++i) c.put(0.0);
  return c.str();
}

inline std::string pose_stamped(double stamp, double x, double y, double yaw, bool with_covariance,
                                bool big_endian = false) {
  Cdr c(big_endian);
  c.header(stamp, "map");
  c.put(x).put(y).put(0.0).put(0.0).put(0.0).put(std::sin(yaw / 2)).put(std::cos(yaw / 2));
  if (with_covariance)
    for (int i = 0; i < 36; ++i) c.put(0.0);
  return c.str();
}

// sensor_msgs/msg/Image: `pixels` holds height * step bytes (or, for a
// test, any other number).
inline std::string image(double stamp, const std::string& frame, std::uint32_t width, std::uint32_t height,
                         const std::string& encoding, std::uint32_t step, const std::string& pixels,
                         bool big_endian = false) {
  Cdr c(big_endian);
  c.header(stamp, frame).put(height).put(width).text(encoding).put<std::uint8_t>(0).put(step);
  c.put<std::uint32_t>(static_cast<std::uint32_t>(pixels.size())).raw(pixels);
  return c.str();
}

// sensor_msgs/msg/CompressedImage
inline std::string compressed_image(double stamp, const std::string& frame, const std::string& format,
                                    const std::string& bytes, bool big_endian = false) {
  Cdr c(big_endian);
  c.header(stamp, frame).text(format).put<std::uint32_t>(static_cast<std::uint32_t>(bytes.size())).raw(bytes);
  return c.str();
}

// sensor_msgs/msg/CameraInfo with plumb_bob and 5 distortion coefficients.
inline std::string camera_info(double stamp, const std::string& frame, std::uint32_t width, std::uint32_t height,
                               double fx, double cx, double cy, double k1, bool big_endian = false) {
  Cdr c(big_endian);
  c.header(stamp, frame).put(height).put(width).text("plumb_bob");
  c.put<std::uint32_t>(5).put(k1).put(0.0).put(0.0).put(0.0).put(0.0);
  for (double v : {fx, 0.0, cx, 0.0, fx, cy, 0.0, 0.0, 1.0}) c.put(v);
  for (int i = 0; i < 9 + 12; ++i) c.put(0.0);
  for (int i = 0; i < 6; ++i) c.put<std::uint32_t>(0);
  c.put<std::uint8_t>(0);
  return c.str();
}

}  // namespace cdr_test
