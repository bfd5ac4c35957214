// Camera images in bags (image_messages.h, bag_cameras.h): the decoders on
// handmade messages (CDR both endians, ROS 1), each encoding's pixels as
// BGR worked out by hand, compressed PNG through the codecs module, the
// camera of a topic, and both players' camera frames: pixels decoded when
// handed on, sizes against CameraInfo, one topic per camera.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "bag_writer.h"
#include "cdr_writer.h"
#include "input_error_of.h"
#include "log_test_files.h"
#include "mcap_writer.h"
#include "sim/logs/image_messages.h"
#include "sim/logs/ros2_bag_player.h"
#include "sim/logs/ros_bag_player.h"
#include "world/png_encoder.h"

namespace {

using sim::MessageEncoding;
using testing::HasSubstr;
using testing_util::input_error_of;

std::string bytes(std::initializer_list<int> v) {
  std::string s;
  for (int b : v) s += static_cast<char>(b);
  return s;
}

cv::Vec3b bgr(const cv::Mat& m, int row, int col) { return m.at<cv::Vec3b>(row, col); }

TEST(ImageMessages, Rgb8WithRowPaddingBecomesBgr) {
  // 2 x 2, rows of 6 pixel bytes padded to a step of 8.
  const std::string pixels = bytes({10, 20, 30, 40, 50, 60, 0, 0, 70, 80, 90, 100, 110, 120, 0, 0});
  for (bool be : {false, true}) {
    const sim::RosImage m =
        sim::decode_image(cdr_test::image(5.25, "west", 2, 2, "rgb8", 8, pixels, be), "f", "m", MessageEncoding::kCdr);
    EXPECT_DOUBLE_EQ(m.header.stamp, 5.25);
    EXPECT_EQ(m.header.frame_id, "west");
    EXPECT_EQ(m.width, 2u);
    EXPECT_EQ(m.height, 2u);
    EXPECT_EQ(m.step, 8u);
    const cv::Mat out = sim::image_to_bgr(m, "f", "m");
    ASSERT_EQ(out.type(), CV_8UC3);
    ASSERT_EQ(out.size(), cv::Size(2, 2));
    EXPECT_EQ(bgr(out, 0, 0), cv::Vec3b(30, 20, 10));
    EXPECT_EQ(bgr(out, 0, 1), cv::Vec3b(60, 50, 40));
    EXPECT_EQ(bgr(out, 1, 0), cv::Vec3b(90, 80, 70));
    EXPECT_EQ(bgr(out, 1, 1), cv::Vec3b(120, 110, 100));
  }
}

TEST(ImageMessages, Bgr8Mono8AndBgra8) {
  const cv::Mat b = sim::image_to_bgr(
      sim::decode_image(bag_test::image(1.0, "c", 1, 1, "bgr8", 3, bytes({1, 2, 3})), "f", "m"), "f", "m");
  EXPECT_EQ(bgr(b, 0, 0), cv::Vec3b(1, 2, 3));
  const cv::Mat g = sim::image_to_bgr(
      sim::decode_image(bag_test::image(1.0, "c", 2, 1, "mono8", 2, bytes({7, 200})), "f", "m"), "f", "m");
  EXPECT_EQ(bgr(g, 0, 0), cv::Vec3b(7, 7, 7));
  EXPECT_EQ(bgr(g, 0, 1), cv::Vec3b(200, 200, 200));
  const cv::Mat a = sim::image_to_bgr(
      sim::decode_image(bag_test::image(1.0, "c", 1, 1, "bgra8", 4, bytes({4, 5, 6, 255})), "f", "m"), "f", "m");
  EXPECT_EQ(bgr(a, 0, 0), cv::Vec3b(4, 5, 6));
}

TEST(ImageMessages, BayerRggbOfARedSceneIsRed) {
  // RGGB: red at even rows and columns. A red scene lights only those.
  const int n = 8;
  std::string pixels(n * n, '\0');
  for (int r = 0; r < n; r += 2)
    for (int c = 0; c < n; c += 2) pixels[r * n + c] = static_cast<char>(200);
  const cv::Mat out = sim::image_to_bgr(
      sim::decode_image(bag_test::image(1.0, "c", n, n, "bayer_rggb8", n, pixels), "f", "m"), "f", "m");
  // Away from the border every pixel is red.
  EXPECT_EQ(bgr(out, 3, 4), cv::Vec3b(0, 0, 200));
  EXPECT_EQ(bgr(out, 4, 3), cv::Vec3b(0, 0, 200));
  // The same bytes read as BGGR put the light at blue's places.
  const cv::Mat blue = sim::image_to_bgr(
      sim::decode_image(bag_test::image(1.0, "c", n, n, "bayer_bggr8", n, pixels), "f", "m"), "f", "m");
  EXPECT_EQ(bgr(blue, 3, 4), cv::Vec3b(200, 0, 0));
}

TEST(ImageMessages, BadImagesNameWhatWasExpected) {
  const auto convert = [](const std::string& encoding, std::uint32_t w, std::uint32_t h, std::uint32_t step,
                          const std::string& px) {
    return input_error_of([&] {
      sim::image_to_bgr(sim::decode_image(cdr_test::image(1.0, "c", w, h, encoding, step, px), "bag.mcap",
                                          "message 7 on /cam/image_raw", MessageEncoding::kCdr),
                        "bag.mcap", "message 7 on /cam/image_raw");
    });
  };
  EXPECT_THAT(convert("yuv422", 2, 1, 4, "abcd"), HasSubstr("message 7 on /cam/image_raw"));
  EXPECT_THAT(convert("yuv422", 2, 1, 4, "abcd"), HasSubstr("got 'yuv422'"));
  EXPECT_THAT(convert("rgb8", 2, 2, 6, std::string(11, 'x')), HasSubstr("2 x 6 = 12 bytes of pixels, got 11"));
  EXPECT_THAT(convert("rgb8", 2, 2, 5, std::string(10, 'x')), HasSubstr("step of at least width x 3 = 6 bytes"));
  EXPECT_THAT(convert("mono8", 0, 2, 0, ""), HasSubstr("got 0x2"));
  // A pixel array longer than the message: the cursor's check.
  std::string cut = cdr_test::image(1.0, "c", 2, 2, "mono8", 2, "abcd");
  cut.resize(cut.size() - 2);
  EXPECT_THAT(input_error_of([&] { sim::decode_image(cut, "bag.mcap", "message 3 on /x", MessageEncoding::kCdr); }),
              HasSubstr("message 3 on /x"));
}

TEST(ImageMessages, PngDecodesToItsPixelsAndCorruptBytesAreAnError) {
  cv::Mat frame(3, 4, CV_8UC3);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) frame.at<cv::Vec3b>(r, c) = cv::Vec3b(10 * c, 20 * r, 7);
  const std::string png = *world::encode_png(frame);
  for (bool be : {false, true}) {
    const sim::RosCompressedImage m = sim::decode_compressed_image(cdr_test::compressed_image(2.0, "c", "png", png, be),
                                                                   "f", "m", MessageEncoding::kCdr);
    EXPECT_EQ(m.format, "png");
    const cv::Mat out = sim::compressed_to_bgr(m, "f", "m");
    ASSERT_EQ(out.size(), frame.size());
    EXPECT_EQ(cv::norm(out, frame, cv::NORM_INF), 0.0);
  }
  sim::RosCompressedImage bad{{}, "png", png.substr(0, 20)};
  EXPECT_THAT(input_error_of([&] { sim::compressed_to_bgr(bad, "bag.mcap", "message 9 on /c/compressed"); }),
              HasSubstr("message 9 on /c/compressed"));
  bad.data = "not an image at all";
  EXPECT_THAT(input_error_of([&] { sim::compressed_to_bgr(bad, "bag.mcap", "m"); }), HasSubstr("decode"));
}

TEST(ImageMessages, CameraInfoFields) {
  const sim::RosCameraInfo i = sim::decode_camera_info(cdr_test::camera_info(3.0, "west", 480, 360, 240.5, 239.5, 179.5, -0.05),
                                                       "f", "m", MessageEncoding::kCdr);
  EXPECT_EQ(i.width, 480u);
  EXPECT_EQ(i.height, 360u);
  EXPECT_EQ(i.distortion_model, "plumb_bob");
  ASSERT_EQ(i.d.size(), 5u);
  EXPECT_DOUBLE_EQ(i.d[0], -0.05);
  EXPECT_DOUBLE_EQ(i.k[0], 240.5);
  EXPECT_DOUBLE_EQ(i.k[2], 239.5);
  EXPECT_DOUBLE_EQ(i.k[5], 179.5);
  EXPECT_DOUBLE_EQ(i.k[8], 1.0);
}

TEST(ImageMessages, CameraOfATopic) {
  EXPECT_EQ(sim::camera_id_of_topic("/west/image_raw"), "west");
  EXPECT_EQ(sim::camera_id_of_topic("/west/image_raw/compressed"), "west");
  EXPECT_EQ(sim::camera_id_of_topic("/west/camera_info"), "west");
  EXPECT_EQ(sim::camera_id_of_topic("/robot/cam1/image_rect_color"), "robot_cam1");
  EXPECT_EQ(sim::camera_id_of_topic("/overhead"), "overhead");
  EXPECT_EQ(sim::camera_id_of_topic("/image_raw"), "camera");
}

// A ROS 2 drive: scans and odometry on /tf 0.1 s apart, a 4 x 2 mono8
// frame of camera west 0.05 s after each scan (its first pixel the step's
// number) and, when asked, a CameraInfo of the given size.
std::string image_bag(int info_width, bool compressed_too = false, int bad_size_at = -1) {
  constexpr std::uint64_t kNs = 1000000000ull;
  std::vector<mcap_test::Channel> channels = {{1, "/tf", "tf2_msgs/msg/TFMessage"},
                                              {2, "/scan", "sensor_msgs/msg/LaserScan"},
                                              {3, "/west/image_raw", "sensor_msgs/msg/Image"},
                                              {4, "/west/camera_info", "sensor_msgs/msg/CameraInfo"}};
  if (compressed_too) channels.push_back({5, "/west/image_raw/compressed", "sensor_msgs/msg/CompressedImage"});
  std::vector<mcap_test::Message> m;
  const auto at = [](double t) { return static_cast<std::uint64_t>(t * kNs + 0.5); };
  if (info_width > 0) m.push_back({4, at(10.0), cdr_test::camera_info(10.0, "west", info_width, 2, 2, 2, 1, 0)});
  for (int k = 0; k < 10; ++k) {
    const double t = 10.0 + 0.1 * k;
    m.push_back({1, at(t), cdr_test::tf_message({{t, "odom", "base_link", 0.1 * k, 0.0, 0.0}})});
    m.push_back({2, at(t), cdr_test::laser_scan(t, "base_link", {1.0f, 2.0f})});
    const int w = k == bad_size_at ? 5 : 4;
    std::string px(static_cast<std::size_t>(2 * w), '\x10');
    px[0] = static_cast<char>(k);
    m.push_back({3, at(t + 0.05), cdr_test::image(t + 0.05, "west", w, 2, "mono8", w, px)});
    if (compressed_too) m.push_back({5, at(t + 0.05), cdr_test::compressed_image(t + 0.05, "west", "png", "")});
  }
  return mcap_test::make_mcap(channels, {m});
}

TEST(BagCameras, FramesInTheStreamWithPixelsWhenHandedOn) {
  logs_test::TempDir dir;
  sim::Ros2BagPlayer player(dir.write("images.mcap", image_bag(4)));
  ASSERT_EQ(player.cameras().size(), 1u);
  EXPECT_EQ(player.cameras()[0].id, "west");
  EXPECT_EQ(player.cameras()[0].width, 4);
  EXPECT_EQ(player.cameras()[0].height, 2);
  ASSERT_TRUE(player.cameras()[0].info.has_value());
  EXPECT_EQ(player.stats().images, 10u);
  // The stream holds the frames without pixels, each after its stamp's scan.
  std::size_t frames = 0;
  for (const auto& m : player.measurements())
    if (const auto* f = std::get_if<world::CameraFrame>(&m)) {
      EXPECT_TRUE(f->image.empty());
      ++frames;
    }
  EXPECT_EQ(frames, 10u);
  int k = 0;
  while (auto m = player.next()) {
    const auto* f = std::get_if<world::CameraFrame>(&*m);
    if (!f) continue;
    EXPECT_EQ(f->camera_id, "west");
    EXPECT_NEAR(f->stamp, 10.05 + 0.1 * k, 1e-9);
    ASSERT_EQ(f->image.size(), cv::Size(4, 2));
    EXPECT_EQ(bgr(f->image, 0, 0), cv::Vec3b(k, k, k));  // the k-th frame's own pixels
    EXPECT_EQ(bgr(f->image, 1, 3), cv::Vec3b(16, 16, 16));
    ++k;
  }
  EXPECT_EQ(k, 10);
  // Again from the start, and with decoding off: no frames at all.
  player.rewind();
  player.set_decode_images(false);
  while (auto m = player.next()) EXPECT_FALSE(std::holds_alternative<world::CameraFrame>(*m));
}

TEST(BagCameras, AFrameOfAnotherSizeThanItsCameraInfoIsAnError) {
  logs_test::TempDir dir;
  const std::string bag = dir.write("images.mcap", image_bag(6));
  const std::string e = input_error_of([&] { sim::Ros2BagPlayer p(bag); });
  EXPECT_THAT(e, HasSubstr("on /west/image_raw"));
  EXPECT_THAT(e, HasSubstr("its CameraInfo gives, 6x2, got 4x2"));
  // Without CameraInfo: each frame the size of the first.
  const std::string bag2 = dir.write("sizes.mcap", image_bag(0, false, 4));
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer p(bag2); }), HasSubstr("the size of its first, 4x2, got 5x2"));
}

TEST(BagCameras, TwoTopicsOfOneCameraAreChosenByName) {
  logs_test::TempDir dir;
  const std::string bag = dir.write("two.mcap", image_bag(4, true));
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer p(bag); }), HasSubstr("--topic camera=NAME"));
  sim::Ros2BagOptions o;
  o.camera_topics = {"/west/image_raw"};
  sim::Ros2BagPlayer player(bag, o);
  EXPECT_EQ(player.stats().images, 10u);
  // The other one holds empty (corrupt) PNGs: named, it fails on its first.
  o.camera_topics = {"/west/image_raw/compressed"};
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer p(bag, o); }), HasSubstr("on /west/image_raw/compressed"));
  o.camera_topics = {"/scan"};
  EXPECT_THAT(input_error_of([&] { sim::Ros2BagPlayer p(bag, o); }), HasSubstr("Image or CompressedImage topic"));
}

TEST(BagCameras, Ros1BagImagesToo) {
  logs_test::TempDir dir;
  const std::vector<bag_test::Connection> connections = {{0, "/tf", "tf/tfMessage"},
                                                         {1, "/base_scan", "sensor_msgs/LaserScan"},
                                                         {2, "/cam/image_raw", "sensor_msgs/Image"}};
  std::vector<bag_test::Message> m;
  for (int k = 0; k < 5; ++k) {
    const double t = 20.0 + 0.1 * k;
    m.push_back({0, t, bag_test::tf_message({{t, "/odom", "/base_link", 0.1 * k, 0.0, 0.0}})});
    m.push_back({1, t, bag_test::laser_scan(t, "/base_link", {1.0f, 2.0f})});
    m.push_back({2, t, bag_test::image(t, "cam", 1, 1, "rgb8", 3, bytes({k, 2, 3}))});
  }
  sim::RosBagPlayer player(dir.write("images.bag", bag_test::make_bag(connections, {m})));
  ASSERT_EQ(player.cameras().size(), 1u);
  EXPECT_EQ(player.cameras()[0].id, "cam");
  int k = 0;
  bool scan_before = false;
  while (auto x = player.next()) {
    if (std::holds_alternative<world::LaserScan>(*x)) scan_before = true;
    const auto* f = std::get_if<world::CameraFrame>(&*x);
    if (!f) continue;
    EXPECT_TRUE(scan_before);  // a frame with its scan's stamp follows the scan, as the simulator sends it
    scan_before = false;
    EXPECT_EQ(bgr(f->image, 0, 0), cv::Vec3b(3, 2, k));
    ++k;
  }
  EXPECT_EQ(k, 5);
}

}  // namespace
