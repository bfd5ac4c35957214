// The one file linked against libopencv_imgcodecs: a module that
// image_codecs.cpp loads with dlopen when an image is first read or written.
#include <fcntl.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <cstdio>
#include <string>
#include <vector>

extern "C" {

__attribute__((visibility("default"))) bool dsmcl_image_encode(const std::string& ext, const cv::Mat& image,
                                                                std::vector<unsigned char>& out) {
  try {
    return cv::imencode(ext, image, out);
  } catch (const cv::Exception&) {
    return false;  // no encoder for that extension
  }
}

__attribute__((visibility("default"))) void dsmcl_image_read_grayscale(const std::string& path, cv::Mat& out) {
  out = cv::imread(path, cv::IMREAD_GRAYSCALE);
}

// cv::imdecode(bytes, cv::IMREAD_COLOR); empty when the bytes do not decode.
// libpng's and libjpeg's own messages ("libpng error: ...", "Corrupt JPEG
// data: ...") go to stderr past OpenCV: silenced here, so that a bad image
// is one line (the caller's error) and a mended one none. (The decode runs
// on the run's one thread; nothing else writes to stderr meanwhile.)
__attribute__((visibility("default"))) void dsmcl_image_decode_color(const unsigned char* data, std::size_t size,
                                                                      cv::Mat& out) {
  std::fflush(stderr);
  const int saved = dup(2);
  const int null = open("/dev/null", O_WRONLY);
  if (saved >= 0 && null >= 0) dup2(null, 2);
  try {
    out = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8U, const_cast<unsigned char*>(data)), cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    out.release();
  }
  std::fflush(stderr);
  if (saved >= 0 && null >= 0) dup2(saved, 2);
  if (saved >= 0) close(saved);
  if (null >= 0) close(null);
}

}  // extern "C"
