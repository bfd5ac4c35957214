#pragma once
// Handmade ROS 1 bags (format 2.0) for the reader's tests: the records
// rosbag writes (bag header, chunks holding connections and messages,
// connections again after them), serialized by hand, chunks optionally
// compressed with bz2 or lz4 frames.

#include <bzlib.h>
#include <lz4frame.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace bag_test {

// Little-endian serialization, as ROS 1 writes messages.
class Bytes {
 public:
  template <typename T>
  Bytes& put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s_.append(b, sizeof(T));
    return *this;
  }
  Bytes& text(const std::string& t) {
    put<std::uint32_t>(static_cast<std::uint32_t>(t.size()));
    s_ += t;
    return *this;
  }
  Bytes& header(std::uint32_t seq, double stamp, const std::string& frame) {
    const auto sec = static_cast<std::uint32_t>(stamp);
    put(seq).put(sec).put(static_cast<std::uint32_t>((stamp - sec) * 1e9 + 0.5));
    return text(frame);
  }
  Bytes& raw(const std::string& bytes) {
    s_ += bytes;
    return *this;
  }
  const std::string& str() const { return s_; }

 private:
  std::string s_;
};

inline std::string laser_scan(double stamp, const std::string& frame, const std::vector<float>& ranges,
                              float angle_min = -1.0f, float increment = 0.5f, float range_min = 0.1f,
                              float range_max = 5.0f) {
  Bytes b;
  b.header(1, stamp, frame).put(angle_min).put(angle_min + increment * (ranges.size() - 1)).put(increment);
  b.put(0.0f).put(0.1f).put(range_min).put(range_max);
  b.put<std::uint32_t>(static_cast<std::uint32_t>(ranges.size()));
  for (float r : ranges) b.put(r);
  b.put<std::uint32_t>(0);  // no intensities
  return b.str();
}

struct Transform {
  double stamp;
  std::string parent, child;
  double x, y, yaw;
};

inline std::string tf_message(const std::vector<Transform>& transforms) {
  Bytes b;
  b.put<std::uint32_t>(static_cast<std::uint32_t>(transforms.size()));
  for (const Transform& t : transforms) {
    b.header(0, t.stamp, t.parent).text(t.child);
    b.put(t.x).put(t.y).put(0.0);
    b.put(0.0).put(0.0).put(std::sin(t.yaw / 2)).put(std::cos(t.yaw / 2));
  }
  return b.str();
}

inline std::string odometry(double stamp, double x, double y, double yaw) {
  Bytes b;
  b.header(0, stamp, "odom").text("base_link");
  b.put(x).put(y).put(0.0).put(0.0).put(0.0).put(std::sin(yaw / 2)).put(std::cos(yaw / 2));
  for (int i = 0; i < 36 + 6 + 36; ++i) b.put(0.0);
  return b.str();
}

inline std::string pose_stamped(double stamp, double x, double y, double yaw) {
  Bytes b;
  b.header(0, stamp, "map");
  b.put(x).put(y).put(0.0).put(0.0).put(0.0).put(std::sin(yaw / 2)).put(std::cos(yaw / 2));
  return b.str();
}

// sensor_msgs/Image and CompressedImage, ROS 1.
inline std::string image(double stamp, const std::string& frame, std::uint32_t width, std::uint32_t height,
                         const std::string& encoding, std::uint32_t step, const std::string& pixels) {
  return Bytes().header(0, stamp, frame).put(height).put(width).text(encoding).put<std::uint8_t>(0).put(step)
      .text(pixels).str();
}

inline std::string compressed_image(double stamp, const std::string& frame, const std::string& format,
                                    const std::string& bytes) {
  return Bytes().header(0, stamp, frame).text(format).text(bytes).str();
}

// One record: header fields (name=value) and data, each length-prefixed.
inline std::string record(const std::vector<std::pair<std::string, std::string>>& fields, const std::string& data) {
  Bytes h;
  for (const auto& [name, value] : fields) h.text(name + "=" + value);
  Bytes r;
  r.text(h.str()).text(data);
  return r.str();
}

inline std::string u32(std::uint32_t v) { return Bytes().put(v).str(); }
inline std::string op(std::uint8_t code) { return std::string(1, static_cast<char>(code)); }

struct Connection {
  std::uint32_t id;
  std::string topic, type;
};

inline std::string connection_record(const Connection& c) {
  Bytes info;
  for (const std::string& f : std::vector<std::string>{"topic=" + c.topic, "type=" + c.type,
                                                       "md5sum=0123456789abcdef0123456789abcdef",
                                                       "message_definition=(not used)", "callerid=/test"})
    info.text(f);
  return record({{"op", op(0x07)}, {"conn", u32(c.id)}, {"topic", c.topic}}, info.str());
}

struct Message {
  std::uint32_t connection;
  double record_time;
  std::string data;
};

inline std::string message_record(const Message& m) {
  const auto sec = static_cast<std::uint32_t>(m.record_time);
  const auto nsec = static_cast<std::uint32_t>((m.record_time - sec) * 1e9 + 0.5);
  return record({{"op", op(0x02)}, {"conn", u32(m.connection)}, {"time", u32(sec) + u32(nsec)}}, m.data);
}

inline std::string compress_bz2(const std::string& plain) {
  std::string out(plain.size() + plain.size() / 100 + 700, '\0');
  unsigned int len = static_cast<unsigned int>(out.size());
  if (BZ2_bzBuffToBuffCompress(out.data(), &len, const_cast<char*>(plain.data()),
                               static_cast<unsigned int>(plain.size()), 9, 0, 0) != BZ_OK)
    throw std::runtime_error("bz2 compression failed");
  out.resize(len);
  return out;
}

inline std::string compress_lz4(const std::string& plain) {
  std::string out(LZ4F_compressFrameBound(plain.size(), nullptr), '\0');
  const std::size_t len = LZ4F_compressFrame(out.data(), out.size(), plain.data(), plain.size(), nullptr);
  if (LZ4F_isError(len)) throw std::runtime_error("lz4 compression failed");
  out.resize(len);
  return out;
}

// A whole bag: each element of `chunks` becomes one chunk holding the
// connections first used in it and its messages; connections repeated at the end.
inline std::string make_bag(const std::vector<Connection>& connections, const std::vector<std::vector<Message>>& chunks,
                       const std::string& compression = "none") {
  std::string out = "#ROSBAG V2.0\n";
  std::string header_data(4096 - 100, ' ');  // rosbag pads the bag header record
  out += record({{"op", op(0x03)}, {"index_pos", std::string(8, '\0')}, {"conn_count", u32(static_cast<std::uint32_t>(connections.size()))},
                 {"chunk_count", u32(static_cast<std::uint32_t>(chunks.size()))}},
                header_data);
  std::vector<bool> written(connections.size(), false);
  for (const auto& chunk : chunks) {
    std::string plain;
    for (const Message& m : chunk) {
      for (std::size_t i = 0; i < connections.size(); ++i)
        if (connections[i].id == m.connection && !written[i]) {
          plain += connection_record(connections[i]);
          written[i] = true;
        }
      plain += message_record(m);
    }
    const std::string data = compression == "bz2" ? compress_bz2(plain) : compression == "lz4" ? compress_lz4(plain) : plain;
    out += record({{"op", op(0x05)}, {"compression", compression}, {"size", u32(static_cast<std::uint32_t>(plain.size()))}}, data);
  }
  for (const Connection& c : connections) out += connection_record(c);
  return out;
}

// A robot driving east at 1 cm per stamp: for each header stamp, the
// odom -> base_link transform on /tf and a five-beam scan on /base_scan,
// both received at that stamp, in chunks of 200 messages. The stamps are the
// log's clock: the caller makes it run backwards, stall or jump.
inline std::string drive_bag(const std::vector<double>& stamps) {
  const std::vector<Connection> connections = {{0, "/tf", "tf/tfMessage"}, {1, "/base_scan", "sensor_msgs/LaserScan"}};
  std::vector<std::vector<Message>> chunks(1);
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    if (chunks.back().size() >= 200) chunks.emplace_back();
    const double x = 2.0 + 0.01 * static_cast<double>(i);
    chunks.back().push_back({0, stamps[i], tf_message({{stamps[i], "odom", "base_link", x, 5.4, 0.0}})});
    chunks.back().push_back({1, stamps[i], laser_scan(stamps[i], "base_link", {1.0f, 1.0f, 1.0f, 1.0f, 1.0f})});
  }
  return make_bag(connections, chunks);
}

}  // namespace bag_test
