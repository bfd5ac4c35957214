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

}  // extern "C"
