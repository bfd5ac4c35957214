// The CAMDET / CAMNODET line format (sim/logs/README.md).

#include "sim/logs/camera_detections.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "log_test_files.h"
#include "world/input_error.h"

namespace {

TEST(PixelDetection, ParsesADetection) {
  const auto d = sim::parse_pixel_detection("CAMDET door_cam 320.5 241 18.5 0.75 12.25 host 12.25", "f.log", 3);
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->camera_id, "door_cam");
  EXPECT_TRUE(d->detected);
  EXPECT_EQ(d->u, 320.5);
  EXPECT_EQ(d->v, 241.0);
  EXPECT_EQ(d->size_px, 18.5);
  EXPECT_EQ(d->confidence, 0.75);
  EXPECT_EQ(d->stamp, 12.25);
}

TEST(PixelDetection, ParsesAFrameWithoutTheRobot) {
  const auto d = sim::parse_pixel_detection("CAMNODET door_cam 13.5", "f.log", 4);
  ASSERT_TRUE(d.has_value());
  EXPECT_FALSE(d->detected);
  EXPECT_EQ(d->stamp, 13.5);
}

TEST(PixelDetection, OtherRecordsAreNotDetections) {
  EXPECT_FALSE(sim::parse_pixel_detection("ODOM 0 0 0 0 0 0 1.0 h 1.0", "f.log", 1).has_value());
  EXPECT_FALSE(sim::parse_pixel_detection("", "f.log", 1).has_value());
}

TEST(PixelDetection, FormatRoundTripsExactly) {
  sim::PixelDetection d;
  d.camera_id = "c1";
  d.u = 1.0 / 3.0;
  d.v = 479.875;
  d.size_px = 12.0;
  d.confidence = 0.1;
  d.stamp = 1311782660.123456789;
  const auto back = sim::parse_pixel_detection(sim::format_pixel_detection(d), "f", 1);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->u, d.u);
  EXPECT_EQ(back->v, d.v);
  EXPECT_EQ(back->confidence, d.confidence);
  EXPECT_EQ(back->stamp, d.stamp);
  d.detected = false;
  const std::string none = sim::format_pixel_detection(d);
  EXPECT_THAT(none, testing::StartsWith("CAMNODET c1 1311782660.123456"));
  EXPECT_EQ(sim::parse_pixel_detection(none, "f", 1)->stamp, d.stamp);
}

TEST(PixelDetection, MalformedLinesNameFileLineAndField) {
  try {
    sim::parse_pixel_detection("CAMDET c1 320 240 18 1.5 2.0", "cams.log", 7);
    FAIL() << "expected an InputError";
  } catch (const world::InputError& e) {
    EXPECT_EQ(e.file(), "cams.log");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.key(), "CAMDET");
    EXPECT_THAT(e.what(), testing::HasSubstr("confidence in [0, 1]"));
  }
  EXPECT_THROW(sim::parse_pixel_detection("CAMDET c1 320 240", "f", 1), world::InputError);
  EXPECT_THROW(sim::parse_pixel_detection("CAMDET c1 320 x 18 0.5 2.0", "f", 1), world::InputError);
  EXPECT_THROW(sim::parse_pixel_detection("CAMDET c1 320 240 0 0.5 2.0", "f", 1), world::InputError);
  EXPECT_THROW(sim::parse_pixel_detection("CAMNODET c1", "f", 1), world::InputError);
}

TEST(PixelDetection, ReadsEveryDetectionOfAFile) {
  const logs_test::TempDir dir;
  const std::string path = dir.write("d.log",
                                     "# cameras\n"
                                     "CAMDET a 1 2 3 0.5 1.0\n"
                                     "ODOM 0 0 0 0 0 0 1.0 h 1.0\n"
                                     "CAMNODET b 1.1\n");
  const auto all = sim::read_pixel_detections(path);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].camera_id, "a");
  EXPECT_EQ(all[1].camera_id, "b");
  EXPECT_THROW(sim::read_pixel_detections(dir.file("missing.log")), world::InputError);
}

}  // namespace
