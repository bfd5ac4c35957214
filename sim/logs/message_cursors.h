#pragma once
// The two serializations of the ROS messages we decode, as cursors with one
// interface, so message_layouts.h spells each layout once for both:
// - Ros1Cursor: ROS 1 (little-endian, packed; strings and arrays prefixed
//   by a uint32 length; header with seq);
// - CdrCursor: ROS 2's CDR, XCDR1 (the 4-byte encapsulation header picks
//   big or little endian; each primitive aligned to its size from the end
//   of that header; strings carry their NUL; header without seq).
// Both read fields in order, refuse to read past the message, and check it
// ends where the layout does.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "sim/logs/ros_messages.h"
#include "world/input_error.h"

namespace sim {

class CursorBase {
 public:
  CursorBase(const std::string& data, const std::string& file, const std::string& where)
      : data_(data), file_(file), where_(where) {}
  [[noreturn]] void fail(const std::string& expected) const {
    throw world::InputError(file_, 0, where_,
                            "expected " + expected + " (at byte " + std::to_string(pos_) +
                                " of the message: a message of another type or layout?)");
  }
  std::size_t size() const { return data_.size(); }

 protected:
  void need(std::size_t n, const char* what) const {
    if (data_.size() - pos_ < n) fail(std::string(what) + ", but the message ends at byte " + std::to_string(pos_));
  }
  // The message must end here, or within `padding` bytes more.
  void end_within(std::size_t padding) const {
    if (pos_ > data_.size() || data_.size() - pos_ > padding)
      fail("the message to end after " + std::to_string(pos_) + " bytes, it has " + std::to_string(data_.size()));
  }
  std::uint32_t checked_length(std::uint32_t n, std::size_t element) const {
    if (n > (data_.size() - pos_) / element)
      fail("an array or string length within the message, got " + std::to_string(n));
    return n;
  }
  const std::string& data_;
  const std::string& file_;
  const std::string& where_;
  std::size_t pos_ = 0;
};

class Ros1Cursor : public CursorBase {
 public:
  static constexpr std::size_t kMinTransformBytes = 76;  // header 16, child name 4, 7 doubles
  using CursorBase::CursorBase;

  template <typename T>
  T scalar() {
    need(sizeof(T), "a field");
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::uint32_t length(std::size_t element = 1) { return checked_length(scalar<std::uint32_t>(), element); }
  std::string text() {
    const std::uint32_t n = length();
    std::string s(data_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<float> floats() {
    const std::uint32_t n = length(4);
    std::vector<float> v(n);
    if (n > 0) std::memcpy(v.data(), data_.data() + pos_, 4ull * n);
    pos_ += 4ull * n;
    return v;
  }
  void skip_doubles(std::size_t n) {
    need(8 * n, "fixed-size fields");
    pos_ += 8 * n;
  }
  // uint8[]: a length, then the bytes.
  std::string bytes() { return text(); }
  std::vector<double> doubles() {
    const std::uint32_t n = length(8);
    std::vector<double> v(n);
    for (double& d : v) d = scalar<double>();
    return v;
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
  void expect_end() const { end_within(0); }
};

class CdrCursor : public CursorBase {
 public:
  // Header 12 (empty frame name, no NUL), child name 4, 7 doubles.
  static constexpr std::size_t kMinTransformBytes = 72;
  CdrCursor(const std::string& data, const std::string& file, const std::string& where)
      : CursorBase(data, file, where) {
    if (data.size() < 4) fail("a 4-byte CDR encapsulation header, the message has " + std::to_string(data.size()));
    const auto kind = static_cast<unsigned char>(data[1]);
    if (data[0] != 0 || kind > 1)
      fail("plain CDR (encapsulation 00 00 big-endian or 00 01 little-endian), got " + hex(data[0]) + " " +
           hex(data[1]) + (data[0] == 0 && kind < 4 ? " (parameter-list CDR)" : data[0] == 0 ? " (XCDR2)" : ""));
    big_endian_ = kind == 0;
    pos_ = 4;
  }

  template <typename T>
  T scalar() {
    align(sizeof(T));
    need(sizeof(T), "a field");
    unsigned char b[sizeof(T)];
    std::memcpy(b, data_.data() + pos_, sizeof(T));
    if (big_endian_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    T v;
    std::memcpy(&v, b, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::uint32_t length(std::size_t element = 1) {
    const std::uint32_t n = scalar<std::uint32_t>();
    if (element > 1) align(element);
    return checked_length(n, element);
  }
  // A string: its length counts the terminating NUL, which must be there.
  std::string text() {
    const std::uint32_t n = length();
    if (n == 0) return "";
    if (data_[pos_ + n - 1] != '\0') fail("a string ending in its NUL byte (CDR)");
    std::string s(data_.data() + pos_, n - 1);
    pos_ += n;
    return s;
  }
  std::vector<float> floats() {
    const std::uint32_t n = length(4);
    std::vector<float> v(n);
    for (float& f : v) f = scalar<float>();
    return v;
  }
  std::vector<double> doubles() {
    const std::uint32_t n = length(8);
    std::vector<double> v(n);
    for (double& d : v) d = scalar<double>();
    return v;
  }
  // uint8[] (sequence<uint8>): a length, then the bytes, no NUL, no alignment.
  std::string bytes() {
    const std::uint32_t n = length();
    std::string s(data_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  void skip_doubles(std::size_t n) {
    align(8);
    need(8 * n, "fixed-size fields");
    pos_ += 8 * n;
  }
  // std_msgs/msg/Header: builtin_interfaces/Time (int32 sec, uint32 nanosec), frame_id.
  RosHeader header() {
    RosHeader h;
    const std::int32_t sec = scalar<std::int32_t>();
    const std::uint32_t nsec = scalar<std::uint32_t>();
    h.stamp = sec + 1e-9 * nsec;
    h.frame_id = text();
    return h;
  }
  // Writers may pad the message to a multiple of 4 bytes.
  void expect_end() const { end_within(3); }

 private:
  static std::string hex(char c) {
    static const char d[] = "0123456789abcdef";
    const auto u = static_cast<unsigned char>(c);
    return std::string{d[u >> 4], d[u & 15]};
  }
  void align(std::size_t n) {
    const std::size_t rel = (pos_ - 4) % n;
    if (rel == 0) return;
    need(n - rel, "alignment padding");
    pos_ += n - rel;
  }
  bool big_endian_ = false;
};

// One layout, read with the cursor of the encoding.
template <class Layout>
auto read_as(MessageEncoding encoding, const std::string& data, const std::string& file, const std::string& where,
             Layout layout) {
  if (encoding == MessageEncoding::kCdr) {
    CdrCursor c(data, file, where);
    return layout(c);
  }
  Ros1Cursor c(data, file, where);
  return layout(c);
}

}  // namespace sim
