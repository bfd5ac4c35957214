#pragma once
// OpenCV's image codecs (cv::imencode, cv::imread), loaded on first use from
// the module image_codecs_module.cpp builds. Linked directly,
// libopencv_imgcodecs brings about 137 shared libraries (GDAL among them)
// that cost every process about 0.14 CPU s at start-up, and most processes
// never read a map image or write anything but PNG (world/png_encoder.h
// writes that without OpenCV).

#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

namespace world::image_codecs {

// Loads the module now; throws std::runtime_error when it cannot (the other
// two load it on first use).
void load();
// cv::imencode; false when OpenCV has no encoder for `ext` (".png").
bool encode(const std::string& ext, const cv::Mat& image, std::vector<unsigned char>& out);
// cv::imread(path, cv::IMREAD_GRAYSCALE); empty when it cannot.
cv::Mat read_grayscale(const std::string& path);
// cv::imdecode(bytes, cv::IMREAD_COLOR); empty when they do not decode.
cv::Mat decode_color(const std::string& bytes);

}  // namespace world::image_codecs
