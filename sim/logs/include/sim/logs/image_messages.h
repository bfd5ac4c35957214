#pragma once
// Camera messages of a bag (ROS 1 or ROS 2 CDR, through the cursors of
// ros_messages.h) and their pixels as the stream's BGR frames:
// sensor_msgs/Image (rgb8, bgr8, rgba8, bgra8, mono8 and the 8-bit bayer
// patterns), sensor_msgs/CompressedImage (PNG, JPEG: OpenCV's imdecode), and
// sensor_msgs/CameraInfo (the image size and intrinsics a camera driver
// recorded). docs/log-formats.md, "Camera images in a bag".

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "sim/logs/ros_messages.h"

namespace sim {

// sensor_msgs/Image
struct RosImage {
  RosHeader header;
  std::uint32_t height = 0, width = 0;  // pixels
  std::string encoding;                 // "rgb8", "bgr8", "mono8", "bayer_rggb8", ...
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;  // bytes per row
  std::string data;        // height * step bytes
};

// sensor_msgs/CompressedImage
struct RosCompressedImage {
  RosHeader header;
  std::string format;  // "png", "jpeg", "bgr8; png compressed bgr8", ...
  std::string data;    // the file's bytes
};

// sensor_msgs/CameraInfo (ROS 1 names D, K, R, P; ROS 2 d, k, r, p: the same layout)
struct RosCameraInfo {
  RosHeader header;
  std::uint32_t height = 0, width = 0;
  std::string distortion_model;   // "plumb_bob", ...
  std::vector<double> d;          // distortion coefficients (plumb_bob: k1 k2 t1 t2 k3)
  std::array<double, 9> k{};      // intrinsics, row major: fx 0 cx; 0 fy cy; 0 0 1
};

RosImage decode_image(const std::string& data, const std::string& file, const std::string& where,
                      MessageEncoding encoding = MessageEncoding::kRos1);
RosCompressedImage decode_compressed_image(const std::string& data, const std::string& file, const std::string& where,
                                           MessageEncoding encoding = MessageEncoding::kRos1);
RosCameraInfo decode_camera_info(const std::string& data, const std::string& file, const std::string& where,
                                 MessageEncoding encoding = MessageEncoding::kRos1);

// Whether image_to_bgr converts this encoding.
bool supported_image_encoding(const std::string& encoding);

// Checks what image_to_bgr needs without converting: a supported encoding,
// width and height > 0, step >= width * bytes per pixel, data of height *
// step bytes. world::InputError (file, `where`, what was expected) otherwise.
void check_image(const RosImage& image, const std::string& file, const std::string& where);

// The image as 8-bit BGR (mono and bayer expanded), rows packed. Throws as check_image.
cv::Mat image_to_bgr(const RosImage& image, const std::string& file, const std::string& where);

// The compressed image decoded (PNG, JPEG, anything imdecode reads) as
// 8-bit BGR. world::InputError when the bytes do not decode.
cv::Mat compressed_to_bgr(const RosCompressedImage& image, const std::string& file, const std::string& where);

// The camera a topic belongs to: the topic without its leading '/' and its
// image_transport tail (/compressed, then /image_raw, /image_rect_color,
// /image_rect, /image_color, /image_mono, /image or /camera_info), other
// '/' as '_': "/west/image_raw" and "/west/image_raw/compressed" give
// "west", "/robot/cam1/camera_info" "robot_cam1"; "camera" when nothing is left.
std::string camera_id_of_topic(const std::string& topic);

}  // namespace sim
