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

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "bag_writer.h"
#include "cdr_writer.h"
#include "mcap_writer.h"

namespace {

// 400 steps of odom -> base_link on /tf and a scan, 0.1 s apart, in chunks of 200 messages.
std::string drive_mcap(const std::string& kind) {
  const std::vector<mcap_test::Channel> channels = {{1, "/tf", "tf2_msgs/msg/TFMessage"},
                                                    {2, "/scan", "sensor_msgs/msg/LaserScan"}};
  std::vector<std::vector<mcap_test::Message>> chunks(1);
  for (int i = 0; i < 400; ++i) {
    if (chunks.back().size() >= 200) chunks.emplace_back();
    const double t = 1000.0 + 0.1 * i;
    const auto ns = static_cast<std::uint64_t>(t * 1e9);
    chunks.back().push_back({1, ns, cdr_test::tf_message({{t, "odom", "base_link", 2.0 + 0.01 * i, 5.4, 0.0}})});
    std::string scan = cdr_test::laser_scan(t, "base_link", {1.0f, 1.0f, 1.0f, 1.0f, 1.0f});
    if (kind == "mcap-long-string" && i == 123) scan[4 + 8] = '\x70';  // the frame name: 112 bytes
    chunks.back().push_back({2, ns, scan});
  }
  mcap_test::Options o;
  if (kind == "mcap-crc") o.corrupt_chunk_crc = 0x10;
  if (kind == "mcap-chunk-length") o.chunk_size_delta = 1u << 20;
  if (kind == "mcap-compression") o.compression = "brotli";
  const std::string f = mcap_test::make_mcap(channels, chunks, o);
  return kind == "mcap-truncated" ? f.substr(0, f.size() * 3 / 4) : f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_test_bag backwards|stalled|jump|mcap-KIND OUT\n");
    return 2;
  }
  const std::string kind = argv[1];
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
