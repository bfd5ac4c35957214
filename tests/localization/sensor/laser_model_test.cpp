#include "localization/sensor/laser_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "localization/config.h"
#include "localization/particle_summary.h"
#include "small_world.h"

namespace localization {
namespace {

using localization_test::hand_scan;
using localization_test::particles_at;
using localization_test::wall_grid;

MclConfig hand_config() {
  MclConfig c;
  LikelihoodFieldParams& p = c.likelihood_field;
  p.hit_weight = 0.9;
  p.random_weight = 0.1;
  p.hit_stddev = 0.5;
  p.max_obstacle_distance = 2.0;
  p.max_beams = 0;
  p.tracking_hit_stddev = 0.25;
  p.tracking_random_weight = 0.1;
  return c;
}

// From (0.5, 2.5) facing +x a 3.4 m reading ends at (3.9, 2.5), half a
// metre from the wall face: log(0.9 exp(-0.5^2 / (2 sigma^2)) + 0.1 / 10),
// sigma 0.5 by the default field and 0.25 by the tracking one (distances
// read in steps of 2 m / 255: within 5 mm).
TEST(LikelihoodFieldLaser, OneBeamByHandByEitherField) {
  const std::unique_ptr<LaserModel> laser = make_laser_model(hand_config(), wall_grid(), nullptr);
  const LaserReading r = laser->read(hand_scan({3.4f}, 0.0, 0.0));
  EXPECT_EQ(r.beams, 1u);
  ASSERT_TRUE(laser->has_tracking_field());
  const ParticleSet p = particles_at({{0.5, 2.5, 0.0}, {0.5, 2.5, 0.0}});
  std::vector<double> by_default, by_tracking;
  laser->log_likelihoods(r, Field::kDefault, p, by_default);
  laser->log_likelihoods(r, Field::kTracking, p, by_tracking);
  EXPECT_NEAR(by_default[0], std::log(0.9 * std::exp(-0.5) + 0.01), 0.01);
  EXPECT_NEAR(by_tracking[0], std::log(0.9 * std::exp(-2.0) + 0.01), 0.02);
  // Both in one pass: each field's own bits, with or without the summary's headings.
  std::vector<double> pair_default, pair_tracking;
  ParticleSummary summary;
  laser->log_likelihood_pairs(r, p, pair_default, pair_tracking, &summary);
  EXPECT_EQ(std::memcmp(pair_default.data(), by_default.data(), 2 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(pair_tracking.data(), by_tracking.data(), 2 * sizeof(double)), 0);
}

TEST(BeamLaser, OneMixtureNoTrackingField) {
  MclConfig c = hand_config();
  c.laser_model = "beam";
  c.beam.max_beams = 0;
  c.beam.table_angles = 16;
  const std::unique_ptr<LaserModel> laser = make_laser_model(c, wall_grid(), nullptr);
  EXPECT_FALSE(laser->has_tracking_field());
  // A max-range reading counts for the beam model (it weighs it); NaN does not.
  const LaserReading r = laser->read(hand_scan({3.5f, 10.0f, NAN}, 0.0, 0.1));
  EXPECT_EQ(r.beams, 2u);
  // The wall 3.5 m ahead: the pose that sees it there beats one 1.5 m closer.
  const ParticleSet p = particles_at({{0.5, 2.5, 0.0}, {2.0, 2.5, 0.0}});
  std::vector<double> out;
  laser->log_likelihoods(r, Field::kDefault, p, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_GT(out[0], out[1] + 1.0);
  EXPECT_GT(laser->setup_seconds(), 0.0);
}

}  // namespace
}  // namespace localization
