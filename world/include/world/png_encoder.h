#pragma once
// PNG encoding with libpng directly: snapshots and frames are written by
// most runs, and OpenCV's encoder would load libopencv_imgcodecs (about 137
// shared libraries, 0.14 CPU s per process; see src/image_codecs.h). No
// row filter, zlib level 1 with its default strategy: faster than OpenCV's
// settings and smaller files on map pictures (the same pixels).

#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>

namespace world {

// 8-bit images with 1 (grey), 3 (BGR) or 4 (BGRA) channels; nullopt for any
// other type (the caller falls back to OpenCV's encoders).
std::optional<std::string> encode_png(const cv::Mat& image);

}  // namespace world
