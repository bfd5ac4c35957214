#include "localization/sensor/occluded_beams.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/sensor/laser_beams.h"
#include "world/ray_cast.h"

namespace localization {
namespace {

// 10 x 5 cells of 1 m from the origin; column 8 (x in [8, 9]) is a wall.
world::OccupancyGrid wall_grid() {
  world::OccupancyGrid g(10, 5, 1.0, Eigen::Vector2d(0, 0));
  for (int r = 0; r < 5; ++r) g.set(8, r, world::OccupancyGrid::kOccupied);
  return g;
}

// Every beam along the sensor's heading (increment 0).
world::LaserScan scan_ahead(std::vector<float> ranges) {
  world::LaserScan s;
  s.ranges = std::move(ranges);
  s.angle_min = 0.0;
  s.angle_increment = 0.0;
  s.range_min = 0.1;
  s.range_max = 20.0;
  return s;
}

TEST(OccludedBeams, ShortAsMappedAndLongAgainstTheRayCast) {
  const world::OccupancyGrid g = wall_grid();
  // From (2, 2.5) facing +x the wall's face is 6 m away.
  const world::LaserScan s = scan_ahead({6.2f, 3.0f, 7.0f, 5.6f, 20.0f, NAN});
  const std::vector<ClassifiedBeam> c = classify_beams(g, nullptr, s, world::Pose2(2, 2.5, 0), 0, 20.0, 0.5);
  ASSERT_EQ(c.size(), 4u);  // the max-range and the NaN readings carry no length
  EXPECT_EQ(c[0].index, 0u);
  EXPECT_EQ(c[0].fit, BeamFit::kAsMapped);  // 0.2 beyond the face: within the margin
  EXPECT_EQ(c[1].fit, BeamFit::kShort);     // 3 m before it: something the map lacks
  EXPECT_EQ(c[2].fit, BeamFit::kLong);      // 1 m through the wall
  EXPECT_EQ(c[3].fit, BeamFit::kAsMapped);  // 0.4 m before it
  EXPECT_EQ(count_fit(c, BeamFit::kShort), 1u);
  EXPECT_EQ(count_fit(c, BeamFit::kLong), 1u);
}

TEST(OccludedBeams, TheSensorsMountingAndTheRobotsHeadingCount) {
  const world::OccupancyGrid g = wall_grid();
  world::LaserScan s = scan_ahead({3.0f});
  s.sensor_pose = world::Pose2(1.0, 0.0, M_PI / 2);  // 1 m ahead, looking left
  // Robot at (4, 2.5) facing -y: the sensor at (4, 1.5) looks along +x, 4 m from the wall.
  const std::vector<ClassifiedBeam> c = classify_beams(g, nullptr, s, world::Pose2(4, 2.5, -M_PI / 2), 0, 20.0, 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].fit, BeamFit::kShort);
  s.ranges = {4.0f};
  EXPECT_EQ(classify_beams(g, nullptr, s, world::Pose2(4, 2.5, -M_PI / 2), 0, 20.0, 0.5)[0].fit, BeamFit::kAsMapped);
}

TEST(OccludedBeams, NothingWithinMaxRangeReadsAsMaxRange) {
  const world::OccupancyGrid g = wall_grid();
  // The wall is 6 m away but the laser reaches 4 m: a 3.8 m reading is as
  // mapped against the 4 m the map allows, a 2 m one is short.
  const world::LaserScan s = scan_ahead({3.8f, 2.0f});
  const std::vector<ClassifiedBeam> c = classify_beams(g, nullptr, s, world::Pose2(2, 2.5, 0), 0, 4.0, 0.5);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].fit, BeamFit::kAsMapped);
  EXPECT_EQ(c[1].fit, BeamFit::kShort);
}

TEST(OccludedBeams, TheSubsampledBeamsOfTheLaserModel) {
  const world::OccupancyGrid g = wall_grid();
  // Five readings, three beams picked (indices 0, 2, 4), as select_beams does.
  const world::LaserScan s = scan_ahead({6.0f, 1.0f, 2.0f, 1.0f, 6.0f});
  const std::vector<ClassifiedBeam> c = classify_beams(g, nullptr, s, world::Pose2(2, 2.5, 0), 3, 20.0, 0.5);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1].index, 2u);
  EXPECT_EQ(c[1].fit, BeamFit::kShort);
  const world::LaserScan only = keep_only(s, c, BeamFit::kShort);
  ASSERT_EQ(only.ranges.size(), 5u);
  EXPECT_FLOAT_EQ(only.ranges[2], 2.0f);
  for (std::size_t i : {0u, 1u, 3u, 4u}) EXPECT_TRUE(std::isnan(only.ranges[i])) << i;
}

TEST(OccludedBeams, TheClearanceFieldChangesNothing) {
  world::OccupancyGrid g(200, 100, 0.05, Eigen::Vector2d(0, 0));
  for (int r = 0; r < 100; ++r) g.set(150, r, world::OccupancyGrid::kOccupied);
  const world::DistanceField clearance(g, 5.0);
  world::LaserScan s;
  s.angle_min = -0.6;
  s.angle_increment = 0.01;
  s.range_min = 0.1;
  s.range_max = 20.0;
  for (int i = 0; i < 120; ++i) s.ranges.push_back(static_cast<float>(3.0 + 0.05 * i));
  const world::Pose2 robot(2.0, 2.5, 0.1);
  const std::vector<ClassifiedBeam> plain = classify_beams(g, nullptr, s, robot, 0, 20.0, 0.3);
  const std::vector<ClassifiedBeam> fast = classify_beams(g, &clearance, s, robot, 0, 20.0, 0.3);
  ASSERT_EQ(plain.size(), fast.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(plain[i].fit, fast[i].fit) << i;
  EXPECT_GT(count_fit(plain, BeamFit::kShort), 0u);
  EXPECT_GT(count_fit(plain, BeamFit::kLong), 0u);
  // The filter's way (one caster for every scan) against world::cast_ray
  // per beam, the loop it replaced: the same classes.
  const std::vector<ClassifiedBeam> held = classify_beams(world::RayCaster(g, &clearance), s, robot, 0, 20.0, 0.3);
  const Eigen::Vector2d sensor = robot.transform_point(s.sensor_pose.translation());
  const std::vector<LaserBeam> beams = select_beams(s, 0, 20.0, false);
  ASSERT_EQ(held.size(), beams.size());
  for (std::size_t i = 0; i < beams.size(); ++i) {
    const double mapped = world::cast_ray(g, sensor, robot.theta + beams[i].angle, 20.0, &clearance).value_or(20.0);
    const BeamFit want = beams[i].range < mapped - 0.3   ? BeamFit::kShort
                         : beams[i].range > mapped + 0.3 ? BeamFit::kLong
                                                         : BeamFit::kAsMapped;
    EXPECT_EQ(held[i].index, beams[i].index) << i;
    EXPECT_EQ(held[i].fit, want) << i;
  }
}

}  // namespace
}  // namespace localization
