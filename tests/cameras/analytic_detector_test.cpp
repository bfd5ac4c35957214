#include "cameras/analytic_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cameras/scene_renderer.h"
#include "cameras/training.h"
#include "rig.h"

namespace {

using namespace cameras;

// The corridor camera at the office's west end, and a robot 3 m in front of it.
const PinholeCamera& corridor() {
  static const PinholeCamera cam = rig::office_cameras()[0];
  return cam;
}
const world::Pose2 kAhead(3.3, 5.2, 0.4);

TEST(AnalyticDetector, NoiseHasTheGivenMoments) {
  AnalyticDetectorParams params;
  params.pixel_noise_stddev = 0.3;
  const RobotAppearance robot;
  AnalyticDetector detector(rig::office(), robot, params, /*seed=*/4);
  const Eigen::Vector2d truth = *corridor().project(marker_centre(robot, kAhead));
  const int n = 20000;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sum_sq = Eigen::Vector2d::Zero();
  for (int i = 0; i < n; ++i) {
    const auto d = detector.detect(corridor(), kAhead);
    ASSERT_TRUE(d);
    const Eigen::Vector2d e = d->centre - truth;
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  const Eigen::Vector2d mean = sum / n;
  // Standard error of the mean 0.3 / sqrt(20000) = 0.002 px; of the stddev ~0.0015 px.
  EXPECT_NEAR(mean.x(), 0.0, 0.01);
  EXPECT_NEAR(mean.y(), 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum_sq.x() / n - mean.x() * mean.x()), 0.3, 0.008);
  EXPECT_NEAR(std::sqrt(sum_sq.y() / n - mean.y() * mean.y()), 0.3, 0.008);
}

TEST(AnalyticDetector, SeesOnlyWhatTheCameraCouldSee) {
  AnalyticDetector detector(rig::office(), RobotAppearance{}, {}, 1);
  EXPECT_TRUE(detector.detect(corridor(), kAhead));
  EXPECT_FALSE(detector.detect(corridor(), world::Pose2(3.3, 9.0, 0.0)));  // in a room, behind the corridor wall
  EXPECT_FALSE(detector.detect(corridor(), world::Pose2(0.2, 3.0, 0.0)));  // beside and below the camera
  AnalyticDetectorParams big;
  big.min_size_px = 200.0;  // no marker is that large
  AnalyticDetector strict(rig::office(), RobotAppearance{}, big, 1);
  EXPECT_FALSE(strict.detect(corridor(), kAhead));
}

TEST(AnalyticDetector, SameSeedSameNoise) {
  AnalyticDetector a(rig::office(), RobotAppearance{}, {}, 9), b(rig::office(), RobotAppearance{}, {}, 9);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.detect(corridor(), kAhead)->centre, b.detect(corridor(), kAhead)->centre);
}

// The fast path must stand in for the rendered one: where both see the
// robot, their centres agree within 1 px on average (issue 5).
TEST(AnalyticDetector, AgreesWithTheRenderedDetector) {
  SceneRenderer renderer(rig::office());
  const std::vector<PinholeCamera> cams = rig::office_cameras();
  const MarkerDetector rendered =
      MarkerDetector::train(render_training_frames(renderer, rig::office(), cams, 6, /*seed=*/21));
  AnalyticDetector analytic(rig::office(), renderer.params().robot, {}, /*seed=*/22);
  std::mt19937_64 rng(23);
  int both = 0, only_rendered = 0, only_analytic = 0;
  double sum = 0.0;
  for (const PinholeCamera& cam : cams) {
    for (int i = 0; i < 60; ++i) {
      DynamicScene scene;
      scene.robot = random_pose_in_view(cam, rig::office(), renderer.params().robot, rng);
      ASSERT_TRUE(scene.robot);
      const auto r = rendered.detect(renderer.render(cam, scene));
      const auto a = analytic.detect(cam, *scene.robot);
      if (r && a) {
        ++both;
        sum += (r->centre - a->centre).norm();
      }
      only_rendered += r && !a;
      only_analytic += a && !r;
    }
  }
  const double mean = sum / std::max(both, 1);
  std::printf("[ figures  ] analytic vs rendered: %d frames both, mean distance %.3f px; only rendered %d, only "
              "analytic %d\n",
              both, mean, only_rendered, only_analytic);
  EXPECT_GT(both, 150);
  EXPECT_LT(mean, 1.0);
}

}  // namespace
