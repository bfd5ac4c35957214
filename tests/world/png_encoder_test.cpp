#include "world/png_encoder.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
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

TEST(PngEncoder, MapPicturesComeOutSmallerThanOpenCvsAndTheSame) {
  // A bird's-eye picture's kind: flat floor, walls, a cloud of dots, text.
  cv::Mat picture(400, 600, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(picture, {0, 0}, {599, 399}, {200, 200, 200}, 12);
  for (int x = 40; x < 600; x += 120) cv::line(picture, {x, 0}, {x, 250}, {40, 40, 40}, 4);
  cv::RNG rng(3);
  for (int i = 0; i < 3000; ++i)
    cv::circle(picture, {200 + static_cast<int>(rng.gaussian(30)), 300 + static_cast<int>(rng.gaussian(20))}, 1,
               {200, 90, 20}, cv::FILLED, cv::LINE_AA);
  cv::putText(picture, "t = 30.0 s   2000 particles", {10, 390}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0});
  const auto png = world::encode_png(picture);
  ASSERT_TRUE(png.has_value());
  std::vector<unsigned char> theirs;
  ASSERT_TRUE(cv::imencode(".png", picture, theirs));
  // zlib's default strategy at level 1 on unfiltered rows: less than
  // OpenCV's RLE on SUB-filtered rows (2.4x on the office's snapshots), and faster.
  EXPECT_LT(png->size(), theirs.size());
  const cv::Mat back = cv::imdecode(bytes(*png), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::norm(back, picture, cv::NORM_INF), 0.0);
}

TEST(PngEncoder, LeavesOtherTypesToTheCaller) {
  EXPECT_FALSE(world::encode_png(cv::Mat(2, 2, CV_16UC1, cv::Scalar(0))).has_value());
  EXPECT_FALSE(world::encode_png(cv::Mat(2, 2, CV_8UC2, cv::Scalar(0))).has_value());
  EXPECT_FALSE(world::encode_png(cv::Mat()).has_value());
}

}  // namespace
