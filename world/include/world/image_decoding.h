#pragma once
// Compressed images (PNG, JPEG, anything OpenCV's imdecode reads) to pixels,
// through the image codecs module loaded on first use (src/image_codecs.h:
// linking libopencv_imgcodecs would cost every process 0.14 CPU s).

#include <opencv2/core/mat.hpp>
#include <string>

namespace world {

// 8-bit BGR (mono and 16-bit images converted, as cv::IMREAD_COLOR does);
// empty when the bytes do not decode. Throws std::runtime_error when the
// module cannot be loaded.
cv::Mat decode_color_image(const std::string& bytes);

}  // namespace world
