#include "sim/logs/image_messages.h"

#include <opencv2/imgproc.hpp>

#include "message_cursors.h"
#include "message_layouts.h"
#include "world/image_decoding.h"
#include "world/input_error.h"

namespace sim {
namespace {

struct EncodingInfo {
  const char* name;
  int channels;
  int conversion;  // cv::cvtColor code to BGR; -1: already BGR
};

// cv_bridge's correspondence for the bayer patterns (OpenCV names a pattern
// by its second row's first two pixels).
constexpr EncodingInfo kEncodings[] = {
    {"bgr8", 3, -1},
    {"8UC3", 3, -1},
    {"rgb8", 3, cv::COLOR_RGB2BGR},
    {"bgra8", 4, cv::COLOR_BGRA2BGR},
    {"rgba8", 4, cv::COLOR_RGBA2BGR},
    {"mono8", 1, cv::COLOR_GRAY2BGR},
    {"8UC1", 1, cv::COLOR_GRAY2BGR},
    {"bayer_rggb8", 1, cv::COLOR_BayerBG2BGR},
    {"bayer_bggr8", 1, cv::COLOR_BayerRG2BGR},
    {"bayer_gbrg8", 1, cv::COLOR_BayerGR2BGR},
    {"bayer_grbg8", 1, cv::COLOR_BayerGB2BGR},
};

const EncodingInfo* encoding_info(const std::string& encoding) {
  for (const EncodingInfo& e : kEncodings)
    if (encoding == e.name) return &e;
  return nullptr;
}

// Images larger than this are refused before anything is allocated for them.
constexpr std::uint64_t kMaxPixels = 1ull << 26;  // 8192 x 8192

}  // namespace

RosImage decode_image(const std::string& data, const std::string& file, const std::string& where, MessageEncoding e) {
  return read_as(e, data, file, where, [](auto& c) { return read_image(c); });
}

RosCompressedImage decode_compressed_image(const std::string& data, const std::string& file, const std::string& where,
                                           MessageEncoding e) {
  return read_as(e, data, file, where, [](auto& c) { return read_compressed_image(c); });
}

RosCameraInfo decode_camera_info(const std::string& data, const std::string& file, const std::string& where,
                                 MessageEncoding e) {
  return read_as(e, data, file, where, [](auto& c) { return read_camera_info(c); });
}

bool supported_image_encoding(const std::string& encoding) { return encoding_info(encoding) != nullptr; }

void check_image(const RosImage& m, const std::string& file, const std::string& where) {
  const EncodingInfo* e = encoding_info(m.encoding);
  if (!e) {
    std::string names;
    for (const EncodingInfo& k : kEncodings) names += (names.empty() ? "" : ", ") + std::string(k.name);
    throw world::InputError(file, 0, where, "expected an image encoding of " + names + ", got '" + m.encoding + "'");
  }
  if (m.width == 0 || m.height == 0 || static_cast<std::uint64_t>(m.width) * m.height > kMaxPixels)
    throw world::InputError(file, 0, where,
                            "expected an image of 1 to " + std::to_string(kMaxPixels) + " pixels, got " +
                                std::to_string(m.width) + "x" + std::to_string(m.height));
  const std::uint64_t row = static_cast<std::uint64_t>(m.width) * static_cast<std::uint64_t>(e->channels);
  if (m.step < row)
    throw world::InputError(file, 0, where,
                            "expected a step of at least width x " + std::to_string(e->channels) + " = " +
                                std::to_string(row) + " bytes (" + m.encoding + "), got " + std::to_string(m.step));
  const std::uint64_t size = static_cast<std::uint64_t>(m.step) * m.height;
  if (m.data.size() != size)
    throw world::InputError(file, 0, where,
                            "expected height x step = " + std::to_string(m.height) + " x " + std::to_string(m.step) +
                                " = " + std::to_string(size) + " bytes of pixels, got " + std::to_string(m.data.size()));
}

cv::Mat image_to_bgr(const RosImage& m, const std::string& file, const std::string& where) {
  check_image(m, file, where);
  const EncodingInfo* e = encoding_info(m.encoding);
  const cv::Mat view(static_cast<int>(m.height), static_cast<int>(m.width), CV_8UC(e->channels),
                     const_cast<char*>(m.data.data()), m.step);
  cv::Mat out;
  if (e->conversion < 0) out = view.clone();
  else cv::cvtColor(view, out, e->conversion);
  return out;
}

cv::Mat compressed_to_bgr(const RosCompressedImage& m, const std::string& file, const std::string& where) {
  if (m.format.find("compressedDepth") != std::string::npos)
    throw world::InputError(file, 0, where, "expected a colour or mono image (png, jpeg), got a depth image ('" + m.format + "')");
  const cv::Mat out = world::decode_color_image(m.data);
  if (out.empty() || out.type() != CV_8UC3)
    throw world::InputError(file, 0, where,
                            "expected compressed image bytes that decode (format '" + m.format + "', " +
                                std::to_string(m.data.size()) + " bytes)");
  return out;
}

std::string camera_id_of_topic(const std::string& topic) {
  std::string t = topic;
  const auto strip = [&t](const std::string& tail) {
    if (t.size() >= tail.size() && t.compare(t.size() - tail.size(), tail.size(), tail) == 0) {
      t.resize(t.size() - tail.size());
      return true;
    }
    return false;
  };
  strip("/compressed");
  for (const char* tail : {"/image_raw", "/image_rect_color", "/image_rect", "/image_color", "/image_mono", "/image",
                           "/camera_info"})
    if (strip(tail)) break;
  while (!t.empty() && t.front() == '/') t.erase(t.begin());
  while (!t.empty() && t.back() == '/') t.pop_back();
  for (char& c : t)
    if (c == '/' || c == ' ') c = '_';
  return t.empty() ? "camera" : t;
}

}  // namespace sim
