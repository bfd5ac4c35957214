#pragma once
// Output files appear complete or not at all: written to a temporary name in
// the same folder, then renamed (DESIGN.md "Run folder").

#include <opencv2/core/mat.hpp>
#include <string>

namespace world {

// Throws world::InputError naming the path and the cause (errno's text)
// when it cannot write: an output that cannot be written is the user's to
// fix, not an internal error.
void write_file_atomically(const std::string& path, const std::string& contents);
// Encodes by extension (.png, .pgm, .jpg) and writes atomically.
void write_image_atomically(const std::string& path, const cv::Mat& image);
// Throws world::InputError when `path` cannot be written (its folder missing,
// not a folder or not writable; the path itself a folder), before a command
// with several outputs writes the first of them.
void check_output_file(const std::string& path);

}  // namespace world
