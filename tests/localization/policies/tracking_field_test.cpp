#include "localization/policies/tracking_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "localization/belief.h"
#include "localization/config.h"
#include "small_world.h"

namespace localization {
namespace {

using localization_test::hand_scan;
using localization_test::particles_at;

std::unique_ptr<LaserModel> hand_laser() {
  MclConfig c;
  c.likelihood_field.max_beams = 0;
  c.likelihood_field.tracking_hit_stddev = 0.08;
  return make_laser_model(c, localization_test::wall_grid(), nullptr);
}

// Four particles at one pose: every one explains the scan alike, so all
// four stay effective (fraction 1) and the tracking field weighs. The switch
// from the default field carries a per-beam level by the difference of the
// two marginals, which here are the two fields' values of that pose.
TEST(TrackingFieldChoice, ACompactTrackWithEnoughEffectiveSamplesWeighsByTheTrackingField) {
  const std::unique_ptr<LaserModel> laser = hand_laser();
  const LaserReading r = laser->read(hand_scan({3.4f, 2.0f}, 0.0, M_PI / 2));
  Belief b;
  b.start(particles_at(std::vector<world::Pose2>(4, world::Pose2(0.5, 2.5, 0.0))));
  TrackingFieldChoice choice(0.5);
  std::vector<double> values, other, by_default, by_tracking;
  const FieldChoice c = choice.choose(*laser, r, b, true, values, other);
  laser->log_likelihoods(r, Field::kDefault, b.particles(), by_default);
  laser->log_likelihoods(r, Field::kTracking, b.particles(), by_tracking);
  EXPECT_EQ(c.field, Field::kTracking);
  EXPECT_TRUE(c.precise_track);
  EXPECT_EQ(std::memcmp(values.data(), by_tracking.data(), 4 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(other.data(), by_default.data(), 4 * sizeof(double)), 0);
  ASSERT_TRUE(c.tracking_sums.has_value());
  EXPECT_NEAR(c.tracking_sums->ess, 4.0, 1e-12);
  ASSERT_TRUE(c.scale_shift.has_value());
  EXPECT_NEAR(*c.scale_shift, (by_tracking[0] - by_default[0]) / 2.0, 1e-12);
  EXPECT_EQ(choice.update_count(), 1u);
  // The same again: no switch, no shift.
  EXPECT_FALSE(choice.choose(*laser, r, b, true, values, other).scale_shift.has_value());
}

TEST(TrackingFieldChoice, NoCompactHypothesisOrTooFewEffectiveSamplesWeighByTheDefaultField) {
  const std::unique_ptr<LaserModel> laser = hand_laser();
  const LaserReading r = laser->read(hand_scan({3.4f}, 0.0, 0.0));
  Belief b;
  b.start(particles_at(std::vector<world::Pose2>(4, world::Pose2(0.5, 2.5, 0.0))));
  std::vector<double> values, other;
  TrackingFieldChoice choice(0.5);
  const FieldChoice lost = choice.choose(*laser, r, b, false, values, other);
  EXPECT_EQ(lost.field, Field::kDefault);
  EXPECT_FALSE(lost.precise_track);
  EXPECT_FALSE(lost.tracking_sums.has_value());
  TrackingFieldChoice demanding(1.5);  // more than all of them
  EXPECT_EQ(demanding.choose(*laser, r, b, true, values, other).field, Field::kDefault);
  EXPECT_EQ(demanding.update_count(), 0u);
}

}  // namespace
}  // namespace localization
