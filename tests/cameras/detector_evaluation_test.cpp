// The marker detector against the truth on rendered frames (issue 5 targets):
// detection rate >= 99% where >= 80% of the marker is visible and it spans
// >= 8 px; false positives <= 0.1% of frames without a robot (with a
// similarly coloured distractor); median centre error <= 0.5 px.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <cmath>
#include <optional>
#include <random>

#include "cameras/marker_detector.h"
#include "cameras/scene_renderer.h"
#include "cameras/training.h"
#include "rig.h"
#include "world/random.h"

namespace {

using namespace cameras;

// The marker's projected area (pixels^2) and extent (pixels) as if nothing hid it.
void projected_marker(const PinholeCamera& camera, const RobotAppearance& robot, const world::Pose2& pose,
                      double& area, double& extent) {
  // "Spans 8 px" read as its equivalent diameter: a marker seen edge-on as a
  // 13 x 2 px sliver does not count.
  std::vector<cv::Point2f> points;
  for (const Eigen::Vector3d& p : marker_outline(robot, pose, 64)) {
    const auto q = camera.project(p);
    if (!q) {
      area = extent = 0.0;
      return;
    }
    points.emplace_back(static_cast<float>(q->x()), static_cast<float>(q->y()));
  }
  area = cv::contourArea(points);
  extent = 2.0 * std::sqrt(area / M_PI);
}

// A distractor in the marker's own colours, somewhere on the camera's floor
// at least 1 m from the robot (if any).
MovingObstacle distractor(const PinholeCamera& camera, const RobotAppearance& robot, std::mt19937_64& rng, int i,
                          const std::optional<world::Pose2>& robot_pose = std::nullopt) {
  MovingObstacle o;
  o.shape = i % 2 == 0 ? MovingObstacle::Shape::cylinder : MovingObstacle::Shape::box;
  o.color = (i / 2) % 2 == 0 ? robot.marker.front_color : robot.marker.back_color;
  o.radius = 0.1 + 0.2 * world::uniform01(rng);
  o.size = {0.2 + 0.4 * world::uniform01(rng), 0.2 + 0.4 * world::uniform01(rng)};
  o.height = 0.3 + 1.5 * world::uniform01(rng);
  for (int attempt = 0; attempt < 50; ++attempt) {
    const auto pose = random_pose_in_view(camera, rig::office(), robot, rng);
    if (!pose) continue;
    o.pose = *pose;
    if (!robot_pose || (pose->translation() - robot_pose->translation()).norm() > 1.0 + robot.footprint_radius + 0.6) break;
  }
  return o;
}

TEST(DetectorEvaluation, MeetsTheTargetsOnRenderedFrames) {
  RendererParams params;
  params.image_noise_stddev = 3.0;  // 8-bit levels: a clean but real sensor
  SceneRenderer renderer(rig::office(), params);
  const std::vector<PinholeCamera> cams = rig::office_cameras();
  const MarkerDetector detector =
      MarkerDetector::train(render_training_frames(renderer, rig::office(), cams, 15, /*seed=*/1));

  std::mt19937_64 rng(2);
  int eligible = 0, found = 0, found_elsewhere = 0, detections_on_hard = 0, hard = 0;
  std::vector<double> errors;
  for (const PinholeCamera& camera : cams) {
    for (int i = 0; i < 150; ++i) {
      DynamicScene scene;
      scene.robot = random_pose_in_view(camera, rig::office(), params.robot, rng);
      ASSERT_TRUE(scene.robot);
      if (i % 2 == 1) scene.obstacles.push_back(distractor(camera, params.robot, rng, i, scene.robot));
      const cv::Mat frame = renderer.render(camera, scene);
      const int visible = cv::countNonZero(renderer.render_marker_mask(camera, scene));
      double area = 0.0, extent = 0.0;
      projected_marker(camera, params.robot, *scene.robot, area, extent);
      const Eigen::Vector2d truth = *camera.project(marker_centre(params.robot, *scene.robot));
      const auto d = detector.detect(frame);
      // On the marker: within its radius of the true centre (the centroid of a
      // marker cut by the image edge, or seen large near the corner of a
      // distorting lens, is off by more than a few pixels). Anything else is false.
      const bool on_marker = d && (d->centre - truth).norm() < std::max(3.0, 0.5 * extent + 1.0);
      if (d && !on_marker) ++found_elsewhere;
      if (area > 0.0 && visible >= 0.8 * area && extent >= 8.0) {
        ++eligible;
        if (on_marker) {
          ++found;
          errors.push_back((d->centre - truth).norm());
        }
      } else {
        ++hard;
        detections_on_hard += on_marker ? 1 : 0;
      }
    }
  }
  int negatives = 0, false_positives = 0;
  for (const PinholeCamera& camera : cams) {
    for (int i = 0; i < 50; ++i) {
      // No robot; one object in one of the marker's colours. (Two objects in
      // its two colours touching in the image look like a marker to it.)
      DynamicScene scene;
      scene.obstacles.push_back(distractor(camera, params.robot, rng, i));
      ++negatives;
      false_positives += detector.detect(renderer.render(camera, scene)) ? 1 : 0;
    }
  }
  std::sort(errors.begin(), errors.end());
  const double median = errors.empty() ? 1e9 : errors[errors.size() / 2];
  const double p90 = errors.empty() ? 1e9 : errors[errors.size() * 9 / 10];
  const double rate = eligible ? static_cast<double>(found) / eligible : 0.0;
  // The target is per frame without a robot (issue 5): false positives over
  // the robot-free frames only. A detection away from the robot in a frame
  // with one is wrong too; it is held to the same rate over those frames.
  const double fp_rate = static_cast<double>(false_positives) / negatives;
  const double elsewhere_rate = static_cast<double>(found_elsewhere) / (eligible + hard);
  std::printf("[ figures  ] detection rate %.2f%% (%d of %d eligible frames); also found in %d of %d harder frames\n",
              100.0 * rate, found, eligible, detections_on_hard, hard);
  std::printf("[ figures  ] false positives %d of %d frames without a robot (%.3f%%); %d away from the robot in %d "
              "with one (%.3f%%)\n",
              false_positives, negatives, 100.0 * fp_rate, found_elsewhere, eligible + hard, 100.0 * elsewhere_rate);
  std::printf("[ figures  ] centre error median %.3f px, 90th percentile %.3f px, max %.3f px\n", median, p90,
              errors.empty() ? 0.0 : errors.back());
  EXPECT_GE(eligible, 600);
  EXPECT_GE(rate, 0.99);
  EXPECT_LE(fp_rate, 0.001);
  EXPECT_LE(elsewhere_rate, 0.001);
  EXPECT_LE(median, 0.5);
}

}  // namespace
