#include "world/png_encoder.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace {

// A 7 x 5 image whose every pixel and channel differs, so a swapped channel
// or row shows.
cv::Mat ramp(int type) {
  cv::Mat m(5, 7, type);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols * m.channels(); ++c) m.ptr<unsigned char>(r)[c] = static_cast<unsigned char>(r * 40 + c * 3);
  return m;
}

std::vector<unsigned char> bytes(const std::string& s) { return {s.begin(), s.end()}; }

TEST(PngEncoder, DecodesToTheSamePixelsInGreyBgrAndBgra) {
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    const cv::Mat image = ramp(type);
    const auto png = world::encode_png(image);
    ASSERT_TRUE(png.has_value());
    const cv::Mat back = cv::imdecode(bytes(*png), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.type(), type);
    EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0) << "type " << type;
  }
}

TEST(PngEncoder, WritesOpenCvsBytes) {
  // The same settings as OpenCV's encoder: a snapshot is the same file
  // whichever writes it.
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    std::vector<unsigned char> theirs;
    ASSERT_TRUE(cv::imencode(".png", ramp(type), theirs));
    EXPECT_EQ(bytes(*world::encode_png(ramp(type))), theirs) << "type " << type;
  }
}

TEST(PngEncoder, LeavesOtherTypesToTheCaller) {
  EXPECT_FALSE(world::encode_png(cv::Mat(2, 2, CV_16UC1, cv::Scalar(0))).has_value());
  EXPECT_FALSE(world::encode_png(cv::Mat(2, 2, CV_8UC2, cv::Scalar(0))).has_value());
  EXPECT_FALSE(world::encode_png(cv::Mat()).has_value());
}

}  // namespace
