#include "localization/sensor/beam_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "localization/particles.h"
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
  RayTable t(*g, 10.0, 36, 1e9);
  t.fill_all(nullptr);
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
  RayTable t(*g, 8.0, 15, 1e9);
  t.fill_all(&pool);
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
  const RayTable t(*g, 10.0, 360, 24800.0);
  EXPECT_EQ(t.angles(), 10);
  EXPECT_LE(t.memory_bytes(), 24800u);
  EXPECT_THROW(RayTable(*g, 10.0, 360, 4800.0 + 15999.0), std::invalid_argument);
}

TEST(RayTable, AngleIndexWrapsAround) {
  const RayTable t(*wall_at_zero(), 10.0, 36, 1e9);
  EXPECT_EQ(t.angle_index(0.0), 0);
  EXPECT_EQ(t.angle_index(-2.0 * M_PI / 36), 35);
  EXPECT_EQ(t.angle_index(2.0 * M_PI + 0.01), 0);
  EXPECT_EQ(t.angle_index(M_PI), 18);
}

TEST(BeamModel, MixtureByHand) {
  BeamModelParams p;  // hit 0.85, short 0.05, max 0.05, random 0.05, sigma 0.2, lambda 0.1
  BeamModel m(p, wall_at_zero(), nullptr);
  m.read(one_beam(4.0f));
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
  const BeamScan s = m.read(one_beam(4.05f));
  EXPECT_NEAR(m.expected_range(s, -4.05, 0.05, 0.0, 0), 4.05, 0.0005);
  EXPECT_NEAR(m.log_likelihood(s, -4.05, 0.05, 0.0), std::log(m.probability(4.05, 4.05)), 1e-5);
  // Seen from 1 m farther back the same reading is 1 m short.
  EXPECT_NEAR(m.log_likelihood(s, -5.0 + 0.05, 0.05, 0.0), std::log(m.probability(4.05, 4.95)), 1e-3);
}

TEST(BeamModel, LasersReachingPastTheTableAreCutAtItsLongestRange) {
  BeamModel m(BeamModelParams{}, wall_at_zero(), nullptr);
  world::LaserScan s = one_beam(4.05f);
  s.range_max = 81.83;  // the Intel log's SICK
  BeamScan b;
  ASSERT_NO_THROW(b = m.read(s));
  EXPECT_NEAR(m.log_likelihood(b, -4.05, 0.05, 0.0), std::log(m.probability(4.05, 4.05)), 1e-5);
}

TEST(BeamModel, ParticleInsideAWallExpectsZero) {
  BeamModel m(BeamModelParams{}, wall_at_zero(), nullptr);
  const BeamScan s = m.read(one_beam(4.0f));
  EXPECT_EQ(m.expected_range(s, 0.5, 0.05, 0.0, 0), 0.0);
  EXPECT_NEAR(m.log_likelihood(s, 0.5, 0.05, 0.0), std::log(m.probability(4.0, 0.0)), 1e-5);
}

// n particles uniform over the office (a global localization's first
// update), some inside walls and off the map.
ParticleSet scattered_over(const world::OccupancyGrid& g, std::size_t n) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> x(g.origin().x() - 0.5, g.origin().x() + g.width() * g.resolution() + 0.5),
      y(g.origin().y() - 0.5, g.origin().y() + g.height() * g.resolution() + 0.5), theta(-M_PI, M_PI);
  ParticleSet p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = x(rng);
    p.y[i] = y(rng);
    p.theta[i] = theta(rng);
  }
  return p;
}

std::vector<double> weights(BeamModel& m, const BeamScan& s, const ParticleSet& p, ThreadPool* pool) {
  std::vector<double> out(p.size());
  m.prepare(s, p);
  if (pool)
    pool->parallel_for(p.size(), [&](std::size_t b, std::size_t e) { m.log_likelihoods(s, p, b, e, out.data() + b); });
  else
    m.log_likelihoods(s, p, 0, p.size(), out.data());
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The lazily filled table weighs every particle as the table filled up
// front did (the old constructor's), bit for bit, on 1 and 3 threads, with
// the sensor ahead of the robot's centre; and only the particles' rows are cast.
TEST(BeamModel, LazyTableGivesTheWeightsOfTheFullTable) {
  const auto g = localization_test::office_grid();
  localization_test::OfficeDriver d(g, localization_test::office_loop(), 0, {}, 4);
  d.step();
  world::LaserScan scan = d.scan();
  scan.sensor_pose = world::Pose2(0.2, 0.05, 0.0);
  const ParticleSet p = scattered_over(*g, 3000);
  BeamModelParams params;
  params.table_angles = 90;  // a quarter of the default's casting; the same code

  BeamModel full(params, g, nullptr);
  const BeamScan s = full.read(scan);
  full.fill_table();
  ASSERT_EQ(full.table()->filled_rows(), full.table()->rows());
  const std::vector<double> want = weights(full, s, p, nullptr);

  BeamModel lazy(params, g, nullptr);
  lazy.read(scan);
  EXPECT_EQ(lazy.table()->filled_rows(), 0u);
  EXPECT_TRUE(same_bits(weights(lazy, s, p, nullptr), want));
  EXPECT_GT(lazy.table()->filled_rows(), 1000u);
  EXPECT_LT(lazy.table()->filled_rows(), 3000u);
  EXPECT_GT(lazy.setup_seconds(), 0.0);

  ThreadPool three(3);
  BeamModel threaded(params, g, &three);
  threaded.read(scan);
  EXPECT_TRUE(same_bits(weights(threaded, s, p, &three), want));
  // Half the particles first, then all: the same again.
  ParticleSet half = p;
  half.resize(p.size() / 2);
  BeamModel in_steps(params, g, &three);
  in_steps.read(scan);
  weights(in_steps, s, half, &three);
  EXPECT_TRUE(same_bits(weights(in_steps, s, p, &three), want));
  EXPECT_EQ(in_steps.table()->filled_rows(), lazy.table()->filled_rows());

  // The whole-set call Mcl makes (pre-pass rows reused by the weighing),
  // with the table incomplete and complete, on 1 and 3 threads.
  BeamModel whole(params, g, nullptr), whole3(params, g, &three);
  whole.read(scan);
  whole3.read(scan);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> one(p.size()), three_threads(p.size());
    whole.log_likelihoods(s, p, one.data());
    whole3.log_likelihoods(s, p, three_threads.data());
    EXPECT_TRUE(same_bits(one, want)) << "pass " << pass;
    EXPECT_TRUE(same_bits(three_threads, want)) << "pass " << pass;
    whole.fill_table();
    whole3.fill_table();
  }
}

// The single-pose calls cast their own row.
TEST(BeamModel, SinglePoseCallsCastTheirRow) {
  BeamModel m(BeamModelParams{}, wall_at_zero(), nullptr);
  const BeamScan s = m.read(one_beam(4.05f));
  EXPECT_EQ(m.table()->filled_rows(), 0u);
  m.log_likelihood(s, -4.05, 0.05, 0.0);
  EXPECT_EQ(m.table()->filled_rows(), 1u);
  m.expected_range(s, -3.05, 0.05, 0.0, 0);
  EXPECT_EQ(m.table()->filled_rows(), 2u);
  m.expected_range(s, 0.5, 0.05, 0.0, 0);  // inside the wall: no row
  EXPECT_EQ(m.table()->filled_rows(), 2u);
}

}  // namespace
}  // namespace localization
