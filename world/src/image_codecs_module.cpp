// The one file linked against libopencv_imgcodecs: a module that
// image_codecs.cpp loads with dlopen when an image is first read or written.
#include <opencv2/imgcodecs.hpp>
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
__attribute__((visibility("default"))) void dsmcl_image_decode_color(const unsigned char* data, std::size_t size,
                                                                      cv::Mat& out) {
  try {
    out = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8U, const_cast<unsigned char*>(data)), cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    out.release();
  }
}

}  // extern "C"
