#include "cameras/floor_detection.h"

#include <gtest/gtest.h>

namespace {

using namespace cameras;

// 3 m above (2, 1) looking down, f = 500 px: at the marker plane (0.5 m) one
// pixel is 2.5 / 500 = 5 mm; image u is world +x, image v is world -y.
PinholeCamera downward() {
  CameraIntrinsics k = CameraIntrinsics::from_hfov(640, 480, 1.0);
  k.fx = k.fy = 500.0;
  return PinholeCamera(k, CameraPose::look_at({2, 1, 3}, {2, 1, 0}));
}

TEST(FloorDetection, JacobianOfADownwardCameraIsHeightOverFocalLength) {
  const auto j = back_projection_jacobian(downward(), {319.5, 239.5}, 0.5);
  ASSERT_TRUE(j);
  Eigen::Matrix2d expected;
  expected << 0.005, 0.0, 0.0, -0.005;
  EXPECT_TRUE(j->isApprox(expected, 1e-9)) << *j;
}

TEST(FloorDetection, BackProjectsTheCentreWithPropagatedCovariance) {
  MarkerDetection m;
  m.centre = {319.5 + 100.0, 239.5 - 40.0};
  const auto d = to_floor_detection(downward(), m, 0.5, /*pixel_noise_stddev=*/0.5, 12.5, "cam_a");
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->position.x(), 2.0 + 100 * 0.005, 1e-9);
  EXPECT_NEAR(d->position.y(), 1.0 + 40 * 0.005, 1e-9);
  // (0.5 px * 5 mm/px)^2 = 6.25e-6 m^2 on each axis, uncorrelated.
  EXPECT_NEAR(d->covariance(0, 0), 6.25e-6, 1e-12);
  EXPECT_NEAR(d->covariance(1, 1), 6.25e-6, 1e-12);
  EXPECT_NEAR(d->covariance(0, 1), 0.0, 1e-12);
  EXPECT_EQ(d->camera_id, "cam_a");
  EXPECT_DOUBLE_EQ(d->stamp, 12.5);
  EXPECT_EQ(d->pixel, m.centre);
}

TEST(FloorDetection, FarDetectionsAreTrustedLess) {
  const PinholeCamera wall(CameraIntrinsics::from_hfov(640, 480, 1.2), CameraPose::look_at({0, 0, 2.4}, {4, 0, 0}));
  MarkerDetection near, far;
  near.centre = {319.5, 450.0};
  far.centre = {319.5, 100.0};
  const auto dn = to_floor_detection(wall, near, 0.405, 0.5, 0.0, "w");
  const auto df = to_floor_detection(wall, far, 0.405, 0.5, 0.0, "w");
  ASSERT_TRUE(dn && df);
  EXPECT_GT(df->position.x(), dn->position.x());
  EXPECT_GT(df->covariance.determinant(), 10.0 * dn->covariance.determinant());
  // Along the view the error stretches more than across it.
  EXPECT_GT(df->covariance(0, 0), df->covariance(1, 1));
}

TEST(FloorDetection, NothingForAPixelAboveTheHorizon) {
  const PinholeCamera level(CameraIntrinsics::from_hfov(640, 480, 1.2), CameraPose::look_at({0, 0, 1}, {4, 0, 1}));
  MarkerDetection up;
  up.centre = {319.5, 100.0};
  EXPECT_FALSE(to_floor_detection(level, up, 0.405, 0.5, 0.0, "w"));
}

}  // namespace
