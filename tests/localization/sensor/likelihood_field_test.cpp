#include "localization/sensor/likelihood_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "localization/particles.h"
#include "localization/sensor/laser_beams.h"
#include "office_driver.h"
#include "small_world.h"

namespace localization {
namespace {

// The small world (small_world.h): 5 x 5 cells of 1 m, column 4 a wall.
world::OccupancyGrid wall_grid() { return *localization_test::wall_grid(); }

LikelihoodFieldParams params() {
  LikelihoodFieldParams p;
  p.hit_weight = 0.9;
  p.random_weight = 0.1;
  p.hit_stddev = 0.5;
  p.max_obstacle_distance = 2.0;
  p.max_beams = 0;
  return p;
}

world::LaserScan scan(std::vector<float> ranges, double angle_min, double increment) {
  return localization_test::hand_scan(std::move(ranges), angle_min, increment);
}

TEST(LikelihoodField, SurfaceDistanceOnBothSidesOfTheWall) {
  const LikelihoodFieldModel m(params(), wall_grid());
  EXPECT_NEAR(m.surface_distance(3, 2), 0.5, 1e-6);  // free cell at the face
  EXPECT_NEAR(m.surface_distance(4, 2), 0.5, 1e-6);  // wall cell at the face
  EXPECT_NEAR(m.surface_distance(2, 2), 1.5, 1e-6);
  EXPECT_NEAR(m.surface_distance(0, 0), 2.0, 1e-6);  // 3.5 m, capped at max_obstacle_distance
}

TEST(LikelihoodField, OneBeamByHand) {
  LikelihoodFieldModel m(params(), wall_grid());
  // From (0.5, 2.5) facing +x, a 3.4 m reading ends at (3.9, 2.5): cell
  // (3, 2), half a metre from the wall face.
  const FieldScan s = m.read(scan({3.4f}, 0.0, 0.0));
  ASSERT_EQ(s.beam_count(), 1u);
  const double expected = std::log(0.9 * std::exp(-0.25 / (2 * 0.25)) + 0.1 / 10.0);
  // The filter reads distances in steps of 2 m / 255: within 4 mm of 0.5 m.
  EXPECT_NEAR(m.log_likelihood(s, 0.5, 2.5, 0.0), expected, 0.005);
  EXPECT_NEAR(m.log_p_at_distance(0.5, s.max_range()), expected, 1e-12);
}

TEST(LikelihoodField, MaxRangeAndInvalidReadingsAreSkipped) {
  LikelihoodFieldModel m(params(), wall_grid());
  EXPECT_EQ(m.read(scan({3.4f, 10.0f, std::nanf(""), 0.05f}, 0.0, 0.0)).beam_count(), 1u);
}

TEST(LikelihoodField, EndPointsOffTheMapCountAsFarFromObstacles) {
  LikelihoodFieldModel m(params(), wall_grid());
  const FieldScan s = m.read(scan({1.0f}, M_PI, 0.0));  // ends at (-0.5, 2.5)
  EXPECT_NEAR(m.log_likelihood(s, 0.5, 2.5, 0.0), m.log_p_at_distance(2.0, s.max_range()), 1e-6);
}

TEST(LikelihoodField, ProductOfBeamsIsTheSumOfLogs) {
  LikelihoodFieldModel m(params(), wall_grid());
  // Beams at 0 and pi/2 from (0.5, 0.5): end points (3.9, 0.5), cell (3, 0),
  // d = 0.5; and (0.5, 3.9), cell (0, 3), d = 2 (capped).
  const FieldScan s = m.read(scan({3.4f, 3.4f}, 0.0, M_PI / 2));
  EXPECT_NEAR(m.log_likelihood(s, 0.5, 0.5, 0.0), m.log_p_at_distance(0.5, s.max_range()) + m.log_p_at_distance(2.0, s.max_range()), 0.005);
  ParticleSet p;
  p.resize(2);
  p.x = {0.5, 0.5};
  p.y = {0.5, 0.5};
  p.theta = {0.0, 0.0};
  double out[2];
  m.log_likelihoods(s, Field::kDefault, p, 0, 2, out);
  EXPECT_EQ(out[0], m.log_likelihood(s, 0.5, 0.5, 0.0));
  EXPECT_EQ(out[1], out[0]);
}

// The AVX2 kernel (chosen at run time) against the portable one, bit for
// bit: particles on and off the office map, every beam count from 0 to 70
// (each tail length of the 8-beam loop), beams past the map's edges.
TEST(LikelihoodField, Avx2KernelGivesThePortableKernelsBits) {
  if (!LikelihoodFieldModel::avx2_available()) GTEST_SKIP() << "no AVX2 on this CPU";
  const auto grid = localization_test::office_grid();
  LikelihoodFieldModel model(LikelihoodFieldParams{}, *grid);
  ASSERT_TRUE(model.uses_avx2());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> x(grid->origin().x() - 2.0, grid->origin().x() + grid->width() * grid->resolution() + 2.0);
  std::uniform_real_distribution<double> y(grid->origin().y() - 2.0, grid->origin().y() + grid->height() * grid->resolution() + 2.0);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  ParticleSet p;
  p.resize(500);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = x(rng);
    p.y[i] = y(rng);
    p.theta[i] = heading(rng);
  }
  std::uniform_real_distribution<float> range(0.05f, 12.0f);
  std::size_t compared = 0;
  for (int beams = 0; beams <= 70; ++beams) {
    std::vector<float> ranges(static_cast<std::size_t>(std::max(beams, 1)));
    for (float& r : ranges) r = range(rng);
    world::LaserScan s = scan(ranges, -M_PI / 2, beams > 1 ? M_PI / (beams - 1) : 0.0);
    s.range_max = 30.0;
    if (beams == 0) s.ranges = {std::nanf("")};
    const FieldScan f = model.read(s);
    std::vector<double> fast(p.size()), portable(p.size());
    model.log_likelihoods(f, Field::kDefault, p, 0, p.size(), fast.data());
    for (std::size_t i = 0; i < p.size(); ++i) portable[i] = model.log_likelihood(f, p.x[i], p.y[i], p.theta[i]);
    for (std::size_t i = 0; i < p.size(); ++i, ++compared)
      ASSERT_EQ(std::memcmp(&fast[i], &portable[i], sizeof(double)), 0)
          << beams << " beams, particle " << i << ": " << fast[i] << " against " << portable[i];
  }
  EXPECT_EQ(compared, 71u * 500u);
}

// The tracking field read in the same pass as the default one: each sum has
// the bits of a model with that field alone, in both kernels.
TEST(LikelihoodField, PairOfFieldsGivesEachFieldsOwnBits) {
  const auto grid = localization_test::office_grid();
  const LikelihoodFieldParams both;  // the defaults: 0.15 / 0.05, tracking 0.08 / 0.5
  LikelihoodFieldParams wide = both;
  wide.tracking_hit_stddev = 0.0;
  LikelihoodFieldParams sharp = wide;
  sharp.hit_stddev = both.tracking_hit_stddev;
  sharp.random_weight = both.tracking_random_weight;
  LikelihoodFieldModel pair(both, *grid), alone(wide, *grid), sharp_alone(sharp, *grid);
  ASSERT_TRUE(pair.has_tracking_field());
  ASSERT_FALSE(alone.has_tracking_field());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-1.0, grid->width() * grid->resolution() + 1.0);
  std::uniform_real_distribution<double> y(-1.0, grid->height() * grid->resolution() + 1.0);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  ParticleSet p;
  p.resize(300);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = grid->origin().x() + x(rng);
    p.y[i] = grid->origin().y() + y(rng);
    p.theta[i] = heading(rng);
  }
  std::uniform_real_distribution<float> range(0.05f, 12.0f);
  std::vector<float> ranges(67);  // 16 blocks of 4 and a tail of 3
  for (float& r : ranges) r = range(rng);
  world::LaserScan s = scan(ranges, -M_PI / 2, M_PI / 66);
  s.range_max = 30.0;
  const FieldScan pair_scan = pair.read(s), alone_scan = alone.read(s), sharp_scan = sharp_alone.read(s);
  EXPECT_NE(pair.tracking_log_p_at_distance(0.1, 30.0), pair.log_p_at_distance(0.1, 30.0));
  for (bool avx2 : {false, true}) {
    if (avx2 && !LikelihoodFieldModel::avx2_available()) continue;
    for (LikelihoodFieldModel* m : {&pair, &alone, &sharp_alone}) m->set_use_avx2(avx2);
    std::vector<double> out(p.size()), tracking(p.size()), want(p.size()), want_sharp(p.size());
    pair.log_likelihood_pairs(pair_scan, p, 0, p.size(), out.data(), tracking.data());
    alone.log_likelihoods(alone_scan, Field::kDefault, p, 0, p.size(), want.data());
    sharp_alone.log_likelihoods(sharp_scan, Field::kDefault, p, 0, p.size(), want_sharp.data());
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(std::memcmp(&out[i], &want[i], sizeof(double)), 0) << "avx2 " << avx2 << ", particle " << i;
      ASSERT_EQ(std::memcmp(&tracking[i], &want_sharp[i], sizeof(double)), 0) << "avx2 " << avx2 << ", particle " << i;
    }
    // The headings' cos and sin handed in (a range from particle 7 on): the same bits.
    const Headings headings = headings_of(p);
    std::vector<double> given(p.size()), given_tracking(p.size());
    pair.log_likelihood_pairs(pair_scan, p, 7, p.size(), given.data(), given_tracking.data(), &headings);
    alone.log_likelihoods(alone_scan, Field::kDefault, p, 7, p.size(), want.data() + 7, &headings);
    for (std::size_t i = 7; i < p.size(); ++i) {
      ASSERT_EQ(std::memcmp(&given[i - 7], &out[i], sizeof(double)), 0) << "avx2 " << avx2 << ", particle " << i;
      ASSERT_EQ(std::memcmp(&given_tracking[i - 7], &tracking[i], sizeof(double)), 0) << "avx2 " << avx2 << ", particle " << i;
      ASSERT_EQ(std::memcmp(&want[i], &out[i], sizeof(double)), 0) << "avx2 " << avx2 << ", particle " << i;
    }
  }
}

TEST(LaserBeams, SubsamplesEvenlyKeepingFirstAndLast) {
  world::LaserScan s = scan(std::vector<float>(181, 2.0f), -M_PI / 2, M_PI / 180);
  const std::vector<LaserBeam> b = select_beams(s, 60, 10.0, false);
  ASSERT_EQ(b.size(), 60u);
  EXPECT_NEAR(b.front().angle, -M_PI / 2, 1e-12);
  EXPECT_NEAR(b.back().angle, M_PI / 2, 1e-12);
}

TEST(LaserBeams, EndPointsIncludeTheSensorPose) {
  world::LaserScan s = scan({2.0f}, 0.0, 0.0);
  s.sensor_pose = world::Pose2(0.1, 0.0, M_PI / 2);
  const std::vector<LaserBeam> b = select_beams(s, 0, 10.0, false);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].end_x, 0.1, 1e-12);
  EXPECT_NEAR(b[0].end_y, 2.0, 1e-12);
}

TEST(LaserBeams, MaxRangeReadingsKeptForTheBeamModel) {
  const std::vector<LaserBeam> b = select_beams(scan({12.0f, 3.0f}, 0.0, 0.1), 0, 10.0, true);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_TRUE(b[0].max_range);
  EXPECT_EQ(b[0].range, 10.0);
  EXPECT_FALSE(b[1].max_range);
}

}  // namespace
}  // namespace localization
