#include "cameras/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "osmesa_api.h"
#include "world/generators.h"

namespace {

using namespace cameras;

// A 10 m x 10 m room, walls 2.5 m high, and a wall across it at x = 7.
world::WorldGeometry room() {
  world::WorldGeometry w;
  const Eigen::Vector2d c[4] = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (int i = 0; i < 4; ++i) w.walls.push_back({c[i], c[(i + 1) % 4], 0.1, 2.5, {}});
  w.walls.push_back({{7, 0}, {7, 10}, 0.1, 2.5, {}});
  return w;
}

// 3 m above (5, 5) looking down; image x is world +x, image up is world +y.
PinholeCamera downward(int width = 320, int height = 240) {
  return PinholeCamera(CameraIntrinsics::from_hfov(width, height, 1.2), CameraPose::look_at({5, 5, 3}, {5, 5, 0}));
}

// Centroid (u, v) of the pixels equal to `label` (any non-zero label when 0).
Eigen::Vector2d centroid(const cv::Mat& mask, int label = 0) {
  const cv::Mat sel = label == 0 ? mask > 0 : mask == label;
  const cv::Moments m = cv::moments(sel, true);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

// libOSMesa is loaded by the first renderer, not at start-up: in a fresh
// process (the death test's child re-runs this binary with this test only)
// it is absent until a renderer is made.
TEST(SceneRenderer, LoadsOsmesaOnlyWhenTheFirstRendererIsMade) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        const bool before = osmesa_loaded();
        SceneRenderer renderer(room());
        const bool after = osmesa_loaded() && !renderer.render(downward(64, 48), {}).empty();
        std::exit(!before && after ? 0 : 1 + before);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(SceneRenderer, RendersBgrAtTheCameraResolution) {
  SceneRenderer renderer(room());
  EXPECT_FALSE(renderer.gl_renderer().empty());
  const cv::Mat frame = renderer.render(downward(320, 240), {});
  EXPECT_EQ(frame.type(), CV_8UC3);
  EXPECT_EQ(frame.cols, 320);
  EXPECT_EQ(frame.rows, 240);
}

TEST(SceneRenderer, ShadesTheFloorByTheLight) {
  SceneRenderer renderer(room());
  const cv::Mat frame = renderer.render(downward(), {});
  // Floor (185, 185, 175) facing up; light towards (0.35, 0.55, 1) has
  // z = 1 / sqrt(1.425) = 0.8377: 0.45 + 0.55 * 0.8377 = 0.9107 of the colour.
  const cv::Vec3b px = frame.at<cv::Vec3b>(120, 160);
  EXPECT_NEAR(px[2], 185 * 0.9107, 1.5);  // red
  EXPECT_NEAR(px[1], 185 * 0.9107, 1.5);
  EXPECT_NEAR(px[0], 175 * 0.9107, 1.5);  // blue
}

TEST(SceneRenderer, MarkerMaskIsCentredOnTheProjectedMarker) {
  SceneRenderer renderer(room());
  const PinholeCamera cam = downward();
  DynamicScene scene;
  scene.robot = world::Pose2(4.6, 5.3, 0.0);  // heading +x: front half to the image's right
  const cv::Mat mask = renderer.render_marker_mask(cam, scene);
  ASSERT_GT(cv::countNonZero(mask), 100);
  const Eigen::Vector2d truth = *cam.project(marker_centre(renderer.params().robot, *scene.robot));
  EXPECT_LT((centroid(mask) - truth).norm(), 0.3);
  EXPECT_GT(centroid(mask, 1).x(), truth.x() + 3.0);
  EXPECT_LT(centroid(mask, 2).x(), truth.x() - 3.0);
  // The colour frame shows the marker's front colour where the mask says 1.
  const cv::Mat frame = renderer.render(cam, scene);
  const Eigen::Vector2d front = centroid(mask, 1);
  const cv::Vec3b px = frame.at<cv::Vec3b>(static_cast<int>(std::lround(front.y())), static_cast<int>(std::lround(front.x())));
  EXPECT_GT(px[2], 180);  // magenta: much red and blue, little green
  EXPECT_GT(px[0], 180);
  EXPECT_LT(px[1], 40);
}

TEST(SceneRenderer, NoRobotNoMarker) {
  SceneRenderer renderer(room());
  const PinholeCamera cam = downward();
  EXPECT_EQ(cv::countNonZero(renderer.render_marker_mask(cam, {})), 0);
  DynamicScene with_robot;
  with_robot.robot = world::Pose2(5, 5, 1.0);
  EXPECT_GT(cv::norm(renderer.render(cam, {}), renderer.render(cam, with_robot), cv::NORM_L1), 0.0);
}

TEST(SceneRenderer, WallsAndObstaclesHideTheMarker) {
  SceneRenderer renderer(room());
  // At (3, 5, 1.5) looking along +x: a robot at x = 8 is behind the wall at x = 7.
  const PinholeCamera cam(CameraIntrinsics::from_hfov(640, 480, 1.2), CameraPose::look_at({3, 5, 1.5}, {8, 5, 0.4}));
  DynamicScene scene;
  scene.robot = world::Pose2(8, 5, 0);
  EXPECT_EQ(cv::countNonZero(renderer.render_marker_mask(cam, scene)), 0);
  EXPECT_GT(cv::countNonZero(renderer.render_marker_mask(cam, scene, /*occlusion=*/false)), 20);
  // In front of the wall it is seen, until a tall obstacle stands in between.
  scene.robot = world::Pose2(6, 5, 0);
  EXPECT_GT(cv::countNonZero(renderer.render_marker_mask(cam, scene)), 20);
  MovingObstacle person;
  person.pose = world::Pose2(4.5, 5, 0);
  person.radius = 0.3;
  person.height = 1.8;
  scene.obstacles.push_back(person);
  EXPECT_EQ(cv::countNonZero(renderer.render_marker_mask(cam, scene)), 0);
}

TEST(SceneRenderer, DistortedFramesKeepTheMarkerAtItsProjectedPixel) {
  SceneRenderer renderer(room());
  CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 1.6);
  k.k1 = -0.22;
  k.k2 = 0.05;
  const PinholeCamera cam(k, CameraPose::look_at({1, 1, 2.4}, {5, 4, 0}));
  for (const world::Pose2& pose : {world::Pose2(2.5, 3.5, 0.3), world::Pose2(4.5, 1.5, 2.0), world::Pose2(5.5, 5.5, -1.0)}) {
    DynamicScene scene;
    scene.robot = pose;
    const cv::Mat mask = renderer.render_marker_mask(cam, scene);
    ASSERT_GT(cv::countNonZero(mask), 20);
    const Eigen::Vector2d truth = *cam.project(marker_centre(renderer.params().robot, pose));
    // The centroid of a projected disc is not the projection of its centre:
    // allow for that perspective and lens bias on a marker ~20-40 px across.
    EXPECT_LT((centroid(mask) - truth).norm(), 1.0) << pose.x << " " << pose.y;
  }
}

TEST(SceneRenderer, SameSceneSameFrameAcrossCamerasAndRenderers) {
  SceneRenderer renderer(room());
  const PinholeCamera a = downward(320, 240);
  CameraIntrinsics k = CameraIntrinsics::from_hfov(200, 150, 1.0);
  k.k1 = -0.1;
  const PinholeCamera b(k, CameraPose::look_at({1, 1, 2}, {5, 5, 0}));
  DynamicScene scene;
  scene.robot = world::Pose2(5.2, 4.9, 0.7);
  const cv::Mat first = renderer.render(a, scene);
  const cv::Mat other = renderer.render(b, scene);  // another canvas size in between
  EXPECT_EQ(other.cols, 200);
  EXPECT_EQ(cv::norm(first, renderer.render(a, scene), cv::NORM_INF), 0.0);
  // A second renderer (another context) alongside gives the same pixels.
  SceneRenderer second(room());
  EXPECT_EQ(cv::norm(first, second.render(a, scene), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(other, renderer.render(b, scene), cv::NORM_INF), 0.0);
}

TEST(SceneRenderer, AddsSeededImageNoiseOfTheGivenSize) {
  RendererParams noisy;
  noisy.image_noise_stddev = 4.0;
  noisy.noise_seed = 7;
  SceneRenderer clean_renderer(room()), a(room(), noisy), b(room(), noisy);
  const cv::Mat clean = clean_renderer.render(downward(), {});
  const cv::Mat frame = a.render(downward(), {});
  EXPECT_EQ(cv::norm(frame, b.render(downward(), {}), cv::NORM_INF), 0.0);  // same seed, same noise
  EXPECT_GT(cv::norm(frame, a.render(downward(), {}), cv::NORM_INF), 0.0);  // the next frame's differs
  cv::Mat diff;
  cv::subtract(frame, clean, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  // 230 400 samples: the mean within 0.05 levels, the stddev (rounded to whole levels) near 4.
  EXPECT_NEAR(mean[0], 0.0, 0.05);
  EXPECT_NEAR(stddev[0], 4.0, 0.1);
}

TEST(SceneRenderer, RendersTheOffice) {
  SceneRenderer renderer(world::make_office());
  const PinholeCamera cam(CameraIntrinsics::from_hfov(640, 480, 1.2), CameraPose::look_at({0.3, 5.2, 2.3}, {6, 5.2, 0}));
  const cv::Mat frame = renderer.render(cam, {});
  // Floor, walls and background: several distinct colours, nothing black.
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(grey, &lo, &hi);
  EXPECT_GT(lo, 30.0);
  EXPECT_GT(hi - lo, 40.0);
}

}  // namespace
