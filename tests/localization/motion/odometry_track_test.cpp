#include "localization/motion/odometry_track.h"

#include <gtest/gtest.h>

#include <cmath>

#include "matchers.h"

namespace localization {
namespace {

using testing_util::PoseNear;

TEST(OdometryTrack, WithoutOdometryNothingMoves) {
  OdometryTrack t(5.0);
  EXPECT_FALSE(t.any());
  EXPECT_THAT(t.since_update(), PoseNear(world::Pose2(0, 0, 0), 1e-15));
  EXPECT_FALSE(t.take_motion().has_value());
}

// 1 m ahead, then 1 m to the left turning a quarter: the path is 2 m and a
// quarter turn, the motion since the first reading (1, 1, pi/2).
TEST(OdometryTrack, MotionAndPathSinceTheLastUpdate) {
  OdometryTrack t(5.0);
  t.add({0.0, world::Pose2(0, 0, 0)});
  t.add({1.0, world::Pose2(1, 0, 0)});
  t.add({2.0, world::Pose2(1, 1, M_PI / 2)});
  EXPECT_TRUE(t.any());
  EXPECT_NEAR(t.path_xy(), 2.0, 1e-12);
  EXPECT_NEAR(t.path_theta(), M_PI / 2, 1e-12);
  EXPECT_THAT(t.since_update(), PoseNear(world::Pose2(1, 1, M_PI / 2), 1e-12));
  EXPECT_THAT(*t.from_update_to(0.5), PoseNear(world::Pose2(0.5, 0, 0), 1e-12));
  EXPECT_FALSE(t.from_update_to(-6.0).has_value());  // older than the history
  const std::optional<OdometryTrack::Motion> m = t.take_motion();
  ASSERT_TRUE(m.has_value());
  EXPECT_THAT(m->from, PoseNear(world::Pose2(0, 0, 0), 1e-15));
  EXPECT_THAT(m->to, PoseNear(world::Pose2(1, 1, M_PI / 2), 1e-15));
  EXPECT_NEAR(m->path_xy, 2.0, 1e-12);
  // The track starts again at the latest reading.
  EXPECT_THAT(t.since_update(), PoseNear(world::Pose2(0, 0, 0), 1e-12));
  EXPECT_EQ(t.path_xy(), 0.0);
  // A capture before the update moves particles back: (0, -1, -pi/2) in the frame at (1, 1, pi/2).
  EXPECT_THAT(*t.from_update_to(1.0), PoseNear(world::Pose2(-1, 0, -M_PI / 2), 1e-12));
}

}  // namespace
}  // namespace localization
