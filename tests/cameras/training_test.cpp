#include "cameras/training.h"

#include <gtest/gtest.h>

#include <cmath>

#include "rig.h"

namespace {

using namespace cameras;

TEST(Training, RobotFitsOnlyClearOfObstacles) {
  world::WorldGeometry w;
  world::Box b;
  b.center = {0.0, 0.0};
  b.size = {1.0, 1.0};  // x, y in [-0.5, 0.5]
  w.boxes.push_back(b);
  EXPECT_FALSE(robot_fits(w, {0.0, 0.0}, 0.25));
  EXPECT_FALSE(robot_fits(w, {0.7, 0.0}, 0.25));  // 0.2 m from the face
  EXPECT_TRUE(robot_fits(w, {0.8, 0.0}, 0.25));   // 0.3 m from the face
}

TEST(Training, RandomPosesAreInViewAndFree) {
  std::mt19937_64 rng(3);
  const RobotAppearance robot;
  for (const PinholeCamera& cam : rig::office_cameras()) {
    for (int i = 0; i < 20; ++i) {
      const auto pose = random_pose_in_view(cam, rig::office(), robot, rng);
      ASSERT_TRUE(pose);
      EXPECT_TRUE(cam.in_view(marker_centre(robot, *pose)));
      EXPECT_TRUE(robot_fits(rig::office(), pose->translation(), robot.footprint_radius));
    }
  }
}

TEST(Training, MarkerOutlineLiesOnTheMarker) {
  RobotAppearance robot;
  const world::Pose2 pose(2.0, 1.0, 0.3);
  for (const Eigen::Vector3d& p : marker_outline(robot, pose, 16)) {
    EXPECT_NEAR((p.head<2>() - pose.translation()).norm(), robot.marker.radius, 1e-12);
    EXPECT_DOUBLE_EQ(p.z(), robot.marker_height());
  }
  robot.marker.shape = MarkerStyle::Shape::square;
  for (const Eigen::Vector3d& p : marker_outline(robot, pose, 16)) {
    const Eigen::Vector2d local = pose.inverse_transform_point(p.head<2>());
    EXPECT_NEAR(local.cwiseAbs().maxCoeff(), robot.marker.radius, 1e-12);
  }
}

TEST(Training, RenderedFramesCarryBothMarkerColoursAndRepeat) {
  SceneRenderer renderer(rig::office());
  const std::vector<PinholeCamera> cams = {rig::office_cameras()[0], rig::office_cameras()[3]};
  const auto frames = render_training_frames(renderer, rig::office(), cams, 3, 5);
  ASSERT_EQ(frames.size(), 6u);
  int with_both = 0;
  for (const LabelledFrame& f : frames) {
    EXPECT_EQ(f.image.size(), f.labels.size());
    with_both += cv::countNonZero(f.labels == 1) > 0 && cv::countNonZero(f.labels == 2) > 0;
  }
  EXPECT_GE(with_both, 5);  // a wall may hide one marker
  const auto again = render_training_frames(renderer, rig::office(), cams, 3, 5);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(cv::norm(frames[i].image, again[i].image, cv::NORM_INF), 0.0);
}

}  // namespace
