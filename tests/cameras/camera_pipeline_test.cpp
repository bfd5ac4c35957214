// cameras::CameraPipeline from a CameraSetup with an analytic camera (no
// rendering): a marker pixel back-projected to the floor, the raster for
// negative detections, the views and camera_off events, unknown cameras,
// and an online camera that means nothing until it is calibrated.

#include "cameras/camera_pipeline.h"

#include <gtest/gtest.h>

#include <memory>

#include "rig.h"
#include "world/occupancy_grid.h"

namespace cameras {
namespace {

CameraSetup setup(bool online) {
  CameraSetup s;
  CameraConfig c;
  c.id = "west";
  const PinholeCamera cam = rig::office_cameras().front();  // the corridor's west end
  c.intrinsics = cam.intrinsics();
  c.pose = cam.pose();
  c.detector = CameraConfig::Detector::kAnalytic;
  c.calibration_online = online;
  s.cameras = {c};
  s.geometry = rig::office();
  s.map = std::make_shared<const world::OccupancyGrid>(world::rasterize(s.geometry));
  s.seed = 1;
  return s;
}

// Where the camera sees the robot's marker at `at`.
Eigen::Vector2d pixel_of(const CameraSetup& s, const Eigen::Vector2d& at) {
  return *s.cameras.front().camera().project({at.x(), at.y(), s.robot.marker_height()});
}

TEST(CameraPipeline, BackProjectsAMarkerPixelToTheFloorThroughTheTrueCamera) {
  const CameraSetup s = setup(false);
  const CameraPipeline p(s);
  EXPECT_TRUE(p.has("west"));
  EXPECT_FALSE(p.has("east"));
  EXPECT_EQ(p.renderer(), nullptr);  // analytic: nothing renders
  ASSERT_EQ(p.configs().size(), 1u);
  const Eigen::Vector2d at(4.0, 5.0);
  const auto d = p.to_detection("west", {pixel_of(s, at), 0.0, 1.0}, 2.5);
  ASSERT_TRUE(d);
  EXPECT_LT((d->position - at).norm(), 1e-6);
  EXPECT_EQ(d->stamp, 2.5);
  EXPECT_EQ(d->camera_id, "west");
  EXPECT_GT(d->covariance.determinant(), 0.0);  // from the camera's pixel noise
  EXPECT_FALSE(p.learned_model("west"));
  EXPECT_FALSE(p.to_detection("east", {pixel_of(s, at), 0.0, 1.0}, 2.5));
}

TEST(CameraPipeline, RasterAndViewsCoverWhatTheCameraSees) {
  const CameraSetup s = setup(false);
  CameraPipeline p(s);
  const world::VisibilityRaster* r = p.raster("west");
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->in_view({4.0, 5.2}));
  EXPECT_FALSE(r->in_view({15.0, 2.0}));  // a room the camera does not look into
  EXPECT_NEAR(r->detection_probability({4.0, 5.2}), CameraPipelineParams{}.detection_rate, 1e-6);  // a float per cell
  EXPECT_EQ(p.raster("east"), nullptr);
  ASSERT_FALSE(p.views().empty());
  for (const CameraView& v : p.views()) {
    EXPECT_EQ(v.id, "west");
    EXPECT_TRUE(v.on);
  }
  p.on_event({1.0, "camera_off", "west", 0.0, 0.0, ""});
  for (const CameraView& v : p.views()) EXPECT_FALSE(v.on);
  p.on_event({2.0, "camera_on", "west", 0.0, 0.0, ""});
  for (const CameraView& v : p.views()) EXPECT_TRUE(v.on);
}

TEST(CameraPipeline, AnOnlineCameraIsUnknownUntilCalibrated) {
  const CameraSetup s = setup(true);
  CameraPipeline p(s);
  const Eigen::Vector2d at(4.0, 5.0);
  const MarkerDetection marker{pixel_of(s, at), 0.0, 1.0};
  EXPECT_FALSE(p.to_detection("west", marker, 1.0));
  EXPECT_EQ(p.raster("west"), nullptr);
  EXPECT_TRUE(p.views().empty());
  CameraCalibration calibration;
  calibration.name = "west";
  calibration.camera = s.cameras.front().camera();
  p.set_calibration("west", calibration);
  const auto d = p.to_detection("west", marker, 1.0);
  ASSERT_TRUE(d);
  EXPECT_LT((d->position - at).norm(), 1e-6);  // the learned model's mean: zero here
  EXPECT_TRUE(p.learned_model("west"));
  EXPECT_NE(p.raster("west"), nullptr);
  EXPECT_FALSE(p.views().empty());
}

}  // namespace
}  // namespace cameras
