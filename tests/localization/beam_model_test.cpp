#include "localization/sensor/beam_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/thread_pool.h"
#include "office_driver.h"
#include "world/ray_cast.h"

namespace localization {
namespace {

// 6 m x 2 m at 0.1 m from (-5, -1); everything at x >= 0 is a wall.
std::shared_ptr<const world::OccupancyGrid> wall_at_zero() {
  auto g = std::make_shared<world::OccupancyGrid>(60, 20, 0.1, Eigen::Vector2d(-5, -1));
  for (int r = 0; r < 20; ++r)
    for (int c = 50; c < 60; ++c) g->set(c, r, world::OccupancyGrid::kOccupied);
  return g;
}

world::LaserScan one_beam(float range) {
  world::LaserScan s;
  s.ranges = {range};
  s.range_min = 0.05;
  s.range_max = 10.0;
  return s;
}

TEST(RayTable, WallFourMetresAheadReadsFour) {
  const auto g = wall_at_zero();
  const RayTable t(*g, 10.0, 36, 1e9, nullptr);
  // Cell (9, 10) has its centre at (-4.05, 0.05): 4.05 m from the face x = 0.
  const std::int32_t row = t.row_of(9, 10);
  ASSERT_GE(row, 0);
  EXPECT_NEAR(t.range(row, t.angle_index(0.0)), 4.05, 0.0005);
  EXPECT_EQ(t.row_of(55, 10), -1);  // inside the wall: not tabulated
}

TEST(RayTable, AgreesWithWorldCastRayOnTheOffice) {
  const auto g = localization_test::office_grid();
  ThreadPool pool(2);
  // 15 directions: no exact diagonal, whose rays from cell centres pass
  // exactly through cell corners (a tie either side of which is right).
  const RayTable t(*g, 8.0, 15, 1e9, &pool);
  int compared = 0;
  for (int r = 0; r < g->height(); r += 7)
    for (int c = 0; c < g->width(); c += 7) {
      const std::int32_t row = t.row_of(c, r);
      if (row < 0) continue;
      for (int a = 0; a < t.angles(); ++a) {
        const double angle = 2.0 * M_PI * a / t.angles();
        const double expected = world::cast_ray(*g, g->cell_center(c, r), angle, 8.0).value_or(8.0);
        ASSERT_NEAR(t.range(row, a), std::min(expected, 8.0), 0.0006) << "cell " << c << "," << r << " angle " << a;
        ++compared;
      }
    }
  EXPECT_GT(compared, 10000);
}

TEST(RayTable, AnglesLoweredToFitTheMemoryBudget) {
  const auto g = wall_at_zero();
  // A 1200-cell index (4800 bytes), then 1000 free cells x 2 bytes per
  // direction: 24 800 bytes hold 10 directions.
  const RayTable t(*g, 10.0, 360, 24800.0, nullptr);
  EXPECT_EQ(t.angles(), 10);
  EXPECT_LE(t.memory_bytes(), 24800u);
  EXPECT_THROW(RayTable(*g, 10.0, 360, 4800.0 + 15999.0, nullptr), std::invalid_argument);
}

TEST(RayTable, AngleIndexWrapsAround) {
  const RayTable t(*wall_at_zero(), 10.0, 36, 1e9, nullptr);
  EXPECT_EQ(t.angle_index(0.0), 0);
  EXPECT_EQ(t.angle_index(-2.0 * M_PI / 36), 35);
  EXPECT_EQ(t.angle_index(2.0 * M_PI + 0.01), 0);
  EXPECT_EQ(t.angle_index(M_PI), 18);
}

TEST(BeamModel, MixtureByHand) {
  BeamModelParams p;  // hit 0.85, short 0.05, max 0.05, random 0.05, sigma 0.2, lambda 0.1
  BeamModel m(p, wall_at_zero(), nullptr);
  m.set_scan(one_beam(4.0f));
  const double gauss_peak = 1.0 / (0.2 * std::sqrt(2.0 * M_PI));
  // On the expected range: Gaussian peak + uniform.
  EXPECT_NEAR(m.probability(4.0, 4.0), 0.85 * gauss_peak + 0.05 / 10.0, 1e-12);
  // 1 m short of it: Gaussian tail + exponential + uniform.
  EXPECT_NEAR(m.probability(3.0, 4.0),
              0.85 * gauss_peak * std::exp(-12.5) + 0.05 * 0.1 * std::exp(-0.3) + 0.05 / 10.0, 1e-12);
  // A max-range reading: the point mass (the Gaussian is negligible).
  EXPECT_NEAR(m.probability(10.0, 4.0), 0.05, 1e-12);
}

TEST(BeamModel, LogLikelihoodUsesTheExpectedRange) {
  BeamModel m(BeamModelParams{}, wall_at_zero(), nullptr);
  m.set_scan(one_beam(4.05f));
  EXPECT_NEAR(m.expected_range(-4.05, 0.05, 0.0, 0), 4.05, 0.0005);
  EXPECT_NEAR(m.log_likelihood(-4.05, 0.05, 0.0), std::log(m.probability(4.05, 4.05)), 1e-5);
  // Seen from 1 m farther back the same reading is 1 m short.
  EXPECT_NEAR(m.log_likelihood(-5.0 + 0.05, 0.05, 0.0), std::log(m.probability(4.05, 4.95)), 1e-3);
}

TEST(BeamModel, LasersReachingPastTheTableAreCutAtItsLongestRange) {
  BeamModel m(BeamModelParams{}, wall_at_zero(), nullptr);
  world::LaserScan s = one_beam(4.05f);
  s.range_max = 81.83;  // the Intel log's SICK
  ASSERT_NO_THROW(m.set_scan(s));
  EXPECT_NEAR(m.log_likelihood(-4.05, 0.05, 0.0), std::log(m.probability(4.05, 4.05)), 1e-5);
}

TEST(BeamModel, ParticleInsideAWallExpectsZero) {
  BeamModel m(BeamModelParams{}, wall_at_zero(), nullptr);
  m.set_scan(one_beam(4.0f));
  EXPECT_EQ(m.expected_range(0.5, 0.05, 0.0, 0), 0.0);
  EXPECT_NEAR(m.log_likelihood(0.5, 0.05, 0.0), std::log(m.probability(4.0, 0.0)), 1e-5);
}

}  // namespace
}  // namespace localization
