// cameras::OnlineCalibration with a rig camera and exact pixels: which
// cameras it collects for, unsure positions counted, the calibration at the
// target (close to the true camera, in calibrated()), and a degenerate
// collection that fails with a message instead of a camera.

#include "cameras/online_calibration.h"

#include <gtest/gtest.h>

#include <vector>

#include "rig.h"

namespace cameras {
namespace {

constexpr double kPlane = 0.405;

CameraConfig online_camera(const std::string& id) {
  CameraConfig c;
  c.id = id;
  const PinholeCamera cam = rig::office_cameras().front();  // the corridor's west end
  c.intrinsics = cam.intrinsics();
  c.pose = cam.pose();
  c.calibration_online = true;
  return c;
}

// The corridor floor row by row, consecutive points 0.21 m apart (just
// over the collector's 0.2 m), where the camera sees the marker.
std::vector<Eigen::Vector2d> sweep(const PinholeCamera& camera) {
  std::vector<Eigen::Vector2d> out;
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 38; ++col) {
      const Eigen::Vector2d p(1.5 + 0.21 * (row % 2 ? 37 - col : col), 4.4 + 0.21 * row);
      if (camera.in_view({p.x(), p.y(), kPlane})) out.push_back(p);
    }
  return out;
}

TEST(OnlineCalibration, CollectsOnlyForOnlineCamerasWithoutAFile) {
  CameraConfig fixed = online_camera("fixed");
  fixed.calibration_online = false;
  const OnlineCalibration online({online_camera("west"), online_camera("filed"), fixed}, {"filed"}, rig::office(),
                                 kPlane, "s.yaml");
  EXPECT_FALSE(online.empty());
  EXPECT_TRUE(online.collecting("west"));
  EXPECT_FALSE(online.collecting("filed"));  // its calibration file wins
  EXPECT_FALSE(online.collecting("fixed"));
  EXPECT_TRUE(OnlineCalibration({fixed}, {}, rig::office(), kPlane, "s.yaml").empty());
}

TEST(OnlineCalibration, CalibratesAtTheTargetFromTrustedPositions) {
  const CameraConfig config = online_camera("west");
  const PinholeCamera truth = config.camera();
  OnlineCalibration online({config}, {}, rig::office(), kPlane, "s.yaml");
  const std::vector<Eigen::Vector2d> points = sweep(truth);
  ASSERT_GT(points.size(), 200u);
  // An unsure position first: counted, not paired.
  EXPECT_FALSE(online.on_marker("west", 0.0, *truth.project({points[0].x(), points[0].y(), kPlane}), std::nullopt));
  std::optional<OnlineCalibration::Outcome> outcome;
  std::size_t offered = 0;
  for (const Eigen::Vector2d& p : points) {
    const double stamp = 1.0 + 0.1 * static_cast<double>(offered++);
    outcome = online.on_marker("west", stamp, *truth.project({p.x(), p.y(), kPlane}), p);
    if (outcome) break;
  }
  ASSERT_TRUE(outcome);
  EXPECT_EQ(offered, 200u);  // each over 0.2 m from the last: every one kept
  EXPECT_FALSE(online.collecting("west"));
  ASSERT_TRUE(outcome->calibration) << outcome->message;
  const CameraCalibration& c = *outcome->calibration;
  EXPECT_EQ(c.pairs, 200u);
  EXPECT_LT(c.reprojection_rms_px, 0.05);
  EXPECT_LT((c.camera.pose().position - truth.pose().position).norm(), 0.01);
  EXPECT_NEAR(c.camera.intrinsics().fx, truth.intrinsics().fx, 0.005 * truth.intrinsics().fx);
  ASSERT_TRUE(c.floor_rms_m);
  EXPECT_LT(*c.floor_rms_m, 0.005);
  EXPECT_EQ(outcome->message.rfind("200 pairs, reprojection ", 0), 0u) << outcome->message;
  ASSERT_EQ(online.calibrated().cameras.size(), 1u);
  EXPECT_EQ(online.calibrated().pose_source, "estimate");
  EXPECT_EQ(online.calibrated().marker_height, kPlane);
  EXPECT_EQ(online.calibrated().source, "s.yaml");
  // Done: later markers are not its business.
  EXPECT_FALSE(online.on_marker("west", 99.0, *truth.project({3.0, 5.0, kPlane}), Eigen::Vector2d(3.0, 5.0)));
}

TEST(OnlineCalibration, PairsOnALineFailWithAMessageAndNoCamera) {
  const CameraConfig config = online_camera("west");
  const PinholeCamera truth = config.camera();
  OnlineCalibrationParams params;
  params.pairs.target_pairs = 20;
  OnlineCalibration online({config}, {}, rig::office(), kPlane, "s.yaml", params);
  std::optional<OnlineCalibration::Outcome> outcome;
  for (int k = 0; k < 20 && !outcome; ++k) {
    const Eigen::Vector2d p(2.0 + 0.21 * k, 5.2);
    outcome = online.on_marker("west", k, *truth.project({p.x(), p.y(), kPlane}), p);
  }
  ASSERT_TRUE(outcome);
  EXPECT_FALSE(outcome->calibration);
  EXPECT_EQ(outcome->message.rfind("calibration failed: s.yaml: 'cameras.west': ", 0), 0u) << outcome->message;
  EXPECT_TRUE(online.calibrated().cameras.empty());
}

}  // namespace
}  // namespace cameras
