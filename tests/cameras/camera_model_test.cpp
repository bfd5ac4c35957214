#include "cameras/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using cameras::CameraIntrinsics;
using cameras::CameraPose;
using cameras::PinholeCamera;

// 640 x 480, 90 degrees across: fx = 320 / tan(45 deg) = 320.
CameraIntrinsics wide() { return CameraIntrinsics::from_hfov(640, 480, M_PI / 2.0); }

// At (1, 2, 1.5) looking along world +x: camera x (right) is world -y, y (down) is world -z.
PinholeCamera looking_along_x(const CameraIntrinsics& k = wide()) {
  return PinholeCamera(k, CameraPose::look_at({1.0, 2.0, 1.5}, {5.0, 2.0, 1.5}));
}

TEST(CameraIntrinsics, FromHfovPutsHalfTheWidthAtHalfTheAngle) {
  const CameraIntrinsics k = wide();
  EXPECT_NEAR(k.fx, 320.0, 1e-9);
  EXPECT_NEAR(k.fy, 320.0, 1e-9);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_FALSE(k.has_distortion());
}

TEST(CameraPose, LookAtFollowsOpenCvAxes) {
  const Eigen::Matrix3d r = CameraPose::look_at({0, 0, 1}, {3, 0, 1}).world_from_camera;
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(0, -1, 0)));  // right
  EXPECT_TRUE(r.col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // down
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d(1, 0, 0)));   // forward
  // Straight down: the image's up is world +y, so its x axis is world +x.
  const Eigen::Matrix3d down = CameraPose::look_at({0, 0, 3}, {0, 0, 0}).world_from_camera;
  EXPECT_TRUE(down.col(0).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(down.col(1).isApprox(Eigen::Vector3d(0, -1, 0)));
}

TEST(CameraPose, YawPitchRollMatchesLookAtWithoutRoll) {
  const Eigen::Vector3d eye(2, 1, 2.5), target(5, 5, 0);
  const Eigen::Vector3d d = target - eye;
  const double yaw = std::atan2(d.y(), d.x()), pitch = std::atan2(-d.z(), d.head<2>().norm());
  const CameraPose a = CameraPose::look_at(eye, target), b = CameraPose::from_yaw_pitch_roll(eye, yaw, pitch);
  EXPECT_TRUE(a.world_from_camera.isApprox(b.world_from_camera, 1e-12));
  // A quarter roll turns the camera's x axis into its former y axis.
  const CameraPose c = CameraPose::from_yaw_pitch_roll(eye, yaw, pitch, M_PI / 2.0);
  EXPECT_TRUE(c.world_from_camera.col(0).isApprox(b.world_from_camera.col(1), 1e-12));
}

TEST(PinholeCamera, ProjectsPointsAheadByHand) {
  const PinholeCamera cam = looking_along_x();
  const auto centre = cam.project({4.0, 2.0, 1.5});  // 3 m straight ahead
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 319.5, 1e-9);
  EXPECT_NEAR(centre->y(), 239.5, 1e-9);
  // 1 m to the right (world -y) at 3 m: u = 319.5 + 320 / 3; 0.5 m lower: v = 239.5 + 320 * 0.5 / 3.
  const auto right_low = cam.project({4.0, 1.0, 1.0});
  ASSERT_TRUE(right_low);
  EXPECT_NEAR(right_low->x(), 319.5 + 320.0 / 3.0, 1e-9);
  EXPECT_NEAR(right_low->y(), 239.5 + 160.0 / 3.0, 1e-9);
}

TEST(PinholeCamera, RejectsPointsBehindOrBesideTheCentre) {
  const PinholeCamera cam = looking_along_x();
  EXPECT_FALSE(cam.project({0.0, 2.0, 1.5}));  // 1 m behind
  EXPECT_FALSE(cam.project({1.0, 3.0, 1.5}));  // depth 0
  EXPECT_FALSE(cam.in_view({-3.0, 2.0, 1.5}));
}

TEST(PinholeCamera, InViewChecksTheImageBounds) {
  const PinholeCamera cam = looking_along_x();
  EXPECT_TRUE(cam.in_view({4.0, 2.0, 1.5}));
  EXPECT_TRUE(cam.in_view({4.0, -0.9, 1.5}));   // 2.9 m right at 3 m: u = 629 < 639.5
  EXPECT_FALSE(cam.in_view({4.0, -1.1, 1.5}));  // u = 650
  EXPECT_FALSE(cam.in_view({4.0, 2.0, 4.0}));   // 2.5 m up at 3 m: v = -27
}

TEST(PinholeCamera, DistortionRoundTrips) {
  CameraIntrinsics k = wide();
  k.k1 = 0.1;
  // r^2 = 0.25: 0.5 (1 + 0.1 * 0.25) = 0.5125.
  EXPECT_NEAR(PinholeCamera(k, {}).distort({0.5, 0.0}).x(), 0.5125, 1e-12);
  k.k1 = -0.25;
  k.k2 = 0.06;
  const PinholeCamera cam(k, {});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(-0.8, 0.8);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    if (p.norm() > 0.8) continue;
    EXPECT_LT((cam.undistort(cam.distort(p)) - p).norm(), 1e-10) << p.transpose();
  }
}

TEST(PinholeCamera, RejectsAnglesWhereDistortionFoldsBack) {
  CameraIntrinsics k = wide();
  k.k1 = -0.5;  // d/dr r (1 - 0.5 r^2) = 0 at r^2 = 2/3
  const PinholeCamera cam(k, CameraPose::look_at({0, 0, 0}, {1, 0, 0}));
  EXPECT_TRUE(cam.project({1.0, -0.8, 0.0}));   // normalized radius 0.8 < 0.816
  EXPECT_FALSE(cam.project({1.0, -0.85, 0.0}));
}

TEST(PinholeCamera, BackProjectionInvertsProjectionOnThePlane) {
  CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 1.3);
  k.k1 = -0.2;
  k.k2 = 0.04;
  const PinholeCamera cam(k, CameraPose::look_at({0.5, 0.5, 2.4}, {4.0, 3.0, 0.0}));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(0.0, 8.0);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(coord(rng), coord(rng), 0.405);
    if (!cam.in_view(p)) continue;
    const auto back = cam.back_project_to_plane(*cam.project(p), 0.405);
    ASSERT_TRUE(back);
    EXPECT_LT((*back - p).norm(), 1e-8) << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(PinholeCamera, BackProjectionMissesPlanesBehindOrAboveTheCamera) {
  const PinholeCamera cam = looking_along_x();
  EXPECT_FALSE(cam.back_project_to_plane({319.5, 100.0}, 0.0));  // above the horizon
  EXPECT_FALSE(cam.back_project_to_plane({319.5, 239.5}, 0.0));  // along the horizon
  const auto p = cam.back_project_to_plane({319.5, 239.5 + 320.0}, 0.0);  // 45 degrees down
  ASSERT_TRUE(p);
  EXPECT_TRUE(p->isApprox(Eigen::Vector3d(2.5, 2.0, 0.0), 1e-12));
}

}  // namespace
