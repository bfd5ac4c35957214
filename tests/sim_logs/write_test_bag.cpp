// write_test_bag KIND OUT: writes one of bag_writer.h's handmade bags for the
// dsmcl command's checks (tests/tools/bad_input_test.sh), which cannot make a
// binary bag from bash. KIND:
//   backwards  3000 stamps 0.1 s apart from 1000 s, the clock set back
//              5 minutes after the first 1000 (as the CARMEN case)
//   stalled    1000 stamps 0.1 s apart, then 2000 at one stamp (a clock that
//              stopped for what was minutes of driving)
//   jump       1000 stamps 0.1 s apart, then the clock 10^6 s ahead
// and ROS 2 MCAP files of a short drive (mcap_writer.h), each damaged once:
//   mcap-truncated      cut in the middle of its second chunk
//   mcap-crc            the first chunk's CRC wrong
//   mcap-chunk-length   the first chunk's records longer than the record
//   mcap-long-string    a scan whose frame name runs past the message
//   mcap-compression    chunks compressed with "brotli"
// and the same drive with a camera (a 4 x 2 frame every 10th step), damaged once:
//   mcap-image-corrupt   /cam/image_raw/compressed: the 5th frame's PNG cut in half
//   mcap-image-encoding  /cam/image_raw: Image frames in yuv422
//   mcap-image-size      /cam/image_raw: mono8 4 x 2 frames, its CameraInfo 640 x 480
//   mcap-image-fine      /cam/image_raw: mono8 4 x 2 frames as its CameraInfo says (no damage)
// and, by our own writer (sim/logs/mcap_writer.h), for the oracle to read:
//   written-zstd, written-lz4, written-none   400 scans on /scan (ranges 1 + i / 100,
//                                             2, 3), 400 transforms on /tf, chunks of 16 kB

#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bag_writer.h"
#include "cdr_writer.h"
#include "mcap_writer.h"
#include "sim/logs/mcap_writer.h"
#include "world/png_encoder.h"

namespace {

// 400 steps of odom -> base_link on /tf and a scan, 0.1 s apart, in chunks of 200 messages.
std::string drive_mcap(const std::string& kind) {
  std::vector<mcap_test::Channel> channels = {{1, "/tf", "tf2_msgs/msg/TFMessage"},
                                              {2, "/scan", "sensor_msgs/msg/LaserScan"}};
  const bool images = kind.rfind("mcap-image-", 0) == 0;
  const bool compressed = kind == "mcap-image-corrupt";
  if (images) {
    channels.push_back({3, compressed ? "/cam/image_raw/compressed" : "/cam/image_raw",
                        compressed ? "sensor_msgs/msg/CompressedImage" : "sensor_msgs/msg/Image"});
    channels.push_back({4, "/cam/camera_info", "sensor_msgs/msg/CameraInfo"});
  }
  const std::string frame_png = *world::encode_png(cv::Mat(2, 4, CV_8UC3, cv::Scalar(64, 64, 64)));
  std::vector<std::vector<mcap_test::Message>> chunks(1);
  if (images)
    chunks.back().push_back({4, 1000000000000ull, cdr_test::camera_info(1000.0, "cam", kind == "mcap-image-size" ? 640 : 4,
                                                                         kind == "mcap-image-size" ? 480 : 2, 4, 2, 1, 0)});
  for (int i = 0; i < 400; ++i) {
    if (chunks.back().size() >= 200) chunks.emplace_back();
    const double t = 1000.0 + 0.1 * i;
    const auto ns = static_cast<std::uint64_t>(t * 1e9);
    chunks.back().push_back({1, ns, cdr_test::tf_message({{t, "odom", "base_link", 2.0 + 0.01 * i, 5.4, 0.0}})});
    std::string scan = cdr_test::laser_scan(t, "base_link", {1.0f, 1.0f, 1.0f, 1.0f, 1.0f});
    if (kind == "mcap-long-string" && i == 123) scan[4 + 8] = '\x70';  // the frame name: 112 bytes
    chunks.back().push_back({2, ns, scan});
    if (images && i % 10 == 0) {
      const std::string pixels(8, '\x40');
      if (compressed)
        chunks.back().push_back({3, ns, cdr_test::compressed_image(
                                            t, "cam", "png", i == 40 ? frame_png.substr(0, frame_png.size() / 2) : frame_png)});
      else
        chunks.back().push_back({3, ns, cdr_test::image(t, "cam", 4, 2, kind == "mcap-image-encoding" ? "yuv422" : "mono8",
                                                        4, pixels)});
    }
  }
  mcap_test::Options o;
  if (kind == "mcap-crc") o.corrupt_chunk_crc = 0x10;
  if (kind == "mcap-chunk-length") o.chunk_size_delta = 1u << 20;
  if (kind == "mcap-compression") o.compression = "brotli";
  const std::string f = mcap_test::make_mcap(channels, chunks, o);
  return kind == "mcap-truncated" ? f.substr(0, f.size() * 3 / 4) : f;
}

}  // namespace

std::string written_mcap(const std::string& compression) {
  sim::McapWriterOptions o;
  o.compression = compression == "none" ? "" : compression;
  o.chunk_size = 16 * 1024;
  sim::McapWriter w(o);
  const std::map<std::string, std::string> qos = {{"offered_qos_profiles", ""}};
  const auto scan = w.add_channel(w.add_schema("sensor_msgs/msg/LaserScan", "ros2msg", ""), "/scan", "cdr", qos);
  const auto tf = w.add_channel(w.add_schema("tf2_msgs/msg/TFMessage", "ros2msg", ""), "/tf", "cdr", qos);
  for (int i = 0; i < 400; ++i) {
    const double t = 1000.0 + 0.1 * i;
    const auto ns = static_cast<std::uint64_t>(t * 1e9 + 0.5);
    w.write(tf, ns, ns, cdr_test::tf_message({{t, "odom", "base_link", 0.01 * i, 0.0, 0.0}}));
    w.write(scan, ns, ns, cdr_test::laser_scan(t, "base_link", {1.0f + i / 100.0f, 2.0f, 3.0f}));
  }
  return w.finish();
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_test_bag backwards|stalled|jump|mcap-KIND OUT\n");
    return 2;
  }
  const std::string kind = argv[1];
  if (kind.rfind("written-", 0) == 0) {
    std::ofstream out(argv[2], std::ios::binary);
    out << written_mcap(kind.substr(8));
    return out ? 0 : 1;
  }
  if (kind.rfind("mcap-", 0) == 0) {
    std::ofstream out(argv[2], std::ios::binary);
    out << drive_mcap(kind);
    return out ? 0 : 1;
  }
  std::vector<double> stamps;
  for (int i = 0; i < 3000; ++i) {
    const double t = 1000.0 + 0.1 * i;
    if (kind == "backwards") stamps.push_back(i < 1000 ? t : t - 300.0);
    else if (kind == "stalled") stamps.push_back(i < 1000 ? t : 1100.0);
    else if (kind == "jump") stamps.push_back(i < 1000 ? t : t + 1e6);
    else {
      std::fprintf(stderr, "write_test_bag: unknown kind '%s'\n", argv[1]);
      return 2;
    }
  }
  std::ofstream out(argv[2], std::ios::binary);
  out << bag_test::drive_bag(stamps);
  return out ? 0 : 1;
}
