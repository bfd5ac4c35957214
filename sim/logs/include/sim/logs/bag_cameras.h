#pragma once
// The cameras of a ROS 1 or ROS 2 bag (image topics, image_messages.h) and
// their frames in a player's stream: the stream holds each world::CameraFrame
// without its pixels (an empty image), which stay serialized in the bag
// until the player hands the frame on (BagFrames::hand_on), so a bag's
// images are never all decoded at once.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/logs/image_messages.h"
#include "world/measurements.h"

namespace sim {

// A camera frame's message (Image or CompressedImage), in the bag.
struct BagFrame {
  const std::string* data = nullptr;  // the serialized message (the player keeps the bag), or
  std::function<std::string()> load;  // what reads it from the bag's file (an MCAP's images)
  bool compressed = false;            // CompressedImage; else Image
  std::string where;                  // "message N on TOPIC", for errors
  std::string bytes() const { return load ? load() : *data; }
};

// A camera of the bag: one image topic, and its CameraInfo if recorded.
struct BagCamera {
  std::string id;     // camera_id_of_topic(topic)
  std::string topic;  // Image or CompressedImage
  std::string type;
  int width = 0, height = 0;          // pixels: every frame's (checked)
  std::optional<RosCameraInfo> info;  // the first message on the camera's camera_info topic
  std::size_t frames = 0;
};

// The pixels of a stream frame (image_to_bgr, compressed_to_bgr).
cv::Mat frame_pixels(const BagFrame& frame, MessageEncoding encoding, const std::string& path);

class BagFrames {
 public:
  BagFrames() = default;
  // frames[k]: the k-th camera frame of the stream.
  BagFrames(std::vector<BagFrame> frames, std::vector<BagCamera> cameras, MessageEncoding encoding, std::string path)
      : frames_(std::move(frames)), cameras_(std::move(cameras)), encoding_(encoding), path_(std::move(path)) {}
  // The stream's next measurement as handed on: a camera frame with its
  // pixels (the frames counted in order since rewind), nothing for a frame
  // while decoding is off, anything else as it is.
  std::optional<world::Measurement> hand_on(const world::Measurement& m) {
    const auto* f = std::get_if<world::CameraFrame>(&m);
    if (!f) return m;
    const std::size_t k = next_++;
    if (!decode_) return std::nullopt;
    return world::CameraFrame{f->stamp, f->camera_id, frame_pixels(frames_.at(k), encoding_, path_)};
  }
  void rewind() { next_ = 0; }
  // Off: the stream goes on without its camera frames (nothing looks at them).
  void set_decode(bool on) { decode_ = on; }
  const std::vector<BagCamera>& cameras() const { return cameras_; }

 private:
  std::vector<BagFrame> frames_;
  std::vector<BagCamera> cameras_;
  MessageEncoding encoding_ = MessageEncoding::kRos1;
  std::string path_;
  std::size_t next_ = 0;
  bool decode_ = true;
};

}  // namespace sim
