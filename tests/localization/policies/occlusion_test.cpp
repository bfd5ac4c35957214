#include "localization/policies/occlusion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/config.h"
#include "localization/particles.h"
#include "small_world.h"

namespace localization {
namespace {

using localization_test::hand_scan;

// From (0.5, 2.5): a beam ahead reads the wall 3.5 m away as mapped; one to
// the left reads 1 m where the map is open to its edge: short. Left out,
// the per-beam marginal of one particle at that pose is the first beam's
// log-likelihood alone.
TEST(OcclusionRule, TheShortBeamIsLeftOutOfThePerBeamMarginal) {
  MclConfig c;
  c.likelihood_field.max_beams = 0;
  const auto grid = localization_test::wall_grid();
  const std::unique_ptr<LaserModel> laser = make_laser_model(c, grid, nullptr);
  OcclusionRule rule(*grid, c.likelihood_field, 0.3);
  const world::LaserScan scan = hand_scan({3.5f, 1.0f}, 0.0, M_PI / 2);
  const world::Pose2 pose(0.5, 2.5, 0.0);
  const std::vector<ClassifiedBeam> classes = rule.classify(scan, pose);
  ASSERT_EQ(classes.size(), 2u);
  EXPECT_EQ(classes[0].fit, BeamFit::kAsMapped);
  EXPECT_EQ(classes[1].fit, BeamFit::kShort);
  const ParticleSet one = localization_test::particles_at({pose});
  const LaserReading r = laser->read(scan);
  std::vector<double> ll, ahead;
  laser->log_likelihoods(r, Field::kDefault, one, ll);
  laser->log_likelihoods(laser->read(hand_scan({3.5f}, 0.0, 0.0)), Field::kDefault, one, ahead);
  const double per_beam = rule.log_per_beam(*laser, Field::kDefault, scan, one, nullptr, ll, ll[0], 2, pose);
  EXPECT_NEAR(per_beam, ahead[0], 1e-9);
  EXPECT_EQ(rule.last_short_count(), 1u);
  // Without a tracked mean every beam counts.
  EXPECT_EQ(rule.log_per_beam(*laser, Field::kDefault, scan, one, nullptr, ll, ll[0], 2, std::nullopt), ll[0] / 2.0);
  EXPECT_EQ(rule.last_short_count(), 0u);
}

}  // namespace
}  // namespace localization
