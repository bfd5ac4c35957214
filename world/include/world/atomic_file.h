#pragma once
// Output files appear complete or not at all: written to a temporary name in
// the same folder, then renamed (DESIGN.md "Run folder").

#include <opencv2/core/mat.hpp>
#include <string>

namespace world {

// Throws std::runtime_error naming the path when it cannot write.
void write_file_atomically(const std::string& path, const std::string& contents);
// Encodes by extension (.png, .pgm, .jpg) and writes atomically.
void write_image_atomically(const std::string& path, const cv::Mat& image);

}  // namespace world
