#include "localization/mcl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "matchers.h"
#include "office_driver.h"

namespace localization {
namespace {

using localization_test::office_grid;
using testing_util::PoseNear;

using localization_test::small_config;

// A scan seen from `pose` in the office, noiseless.
world::LaserScan office_scan(const world::Pose2& pose) {
  localization_test::DriverOptions o;
  o.range_stddev = 0.0;
  localization_test::OfficeDriver d(office_grid(), {pose.translation(), pose.translation() + Eigen::Vector2d(std::cos(pose.theta), std::sin(pose.theta))}, 0, o, 1);
  return d.scan();
}

world::OdometryReading odom(double x, double y, double theta) { return {0.0, world::Pose2(x, y, theta)}; }

TEST(Mcl, GlobalInitializationOnlyOnFreeCells) {
  Mcl mcl(small_config(), office_grid(), 1);
  mcl.initialize_global();
  ASSERT_EQ(mcl.size(), 2000u);
  for (std::size_t i = 0; i < mcl.size(); ++i)
    ASSERT_TRUE(office_grid()->is_free({mcl.xs()[i], mcl.ys()[i]})) << mcl.xs()[i] << ", " << mcl.ys()[i];
  EXPECT_NEAR(mcl.effective_sample_size(), 2000.0, 1e-6);
}

TEST(Mcl, GaussianInitializationMoments) {
  Mcl mcl(small_config(), office_grid(), 2);
  Eigen::Matrix3d cov = Eigen::Vector3d(0.04, 0.01, 0.0).asDiagonal();
  mcl.initialize_gaussian(world::Pose2(3, 5, 1.0), cov);
  double sx = 0, sxx = 0, sy = 0, syy = 0;
  for (std::size_t i = 0; i < mcl.size(); ++i) {
    sx += mcl.xs()[i], sxx += mcl.xs()[i] * mcl.xs()[i];
    sy += mcl.ys()[i], syy += mcl.ys()[i] * mcl.ys()[i];
    ASSERT_NEAR(mcl.thetas()[i], 1.0, 1e-12);  // zero heading variance allowed
  }
  const double n = mcl.size();
  EXPECT_NEAR(sx / n, 3.0, 0.015);
  EXPECT_NEAR(std::sqrt(sxx / n - sx * sx / n / n), 0.2, 0.01);
  EXPECT_NEAR(sy / n, 5.0, 0.008);
  EXPECT_NEAR(std::sqrt(syy / n - sy * sy / n / n), 0.1, 0.005);
}

TEST(Mcl, UpdatesOnFirstScanThenOnlyAfterEnoughMotion) {
  MclConfig c = small_config();
  c.update_min_d = 0.2;
  c.update_min_a = 0.3;
  Mcl mcl(c, office_grid(), 3);
  const world::Pose2 start(7, 2, 0);
  mcl.initialize_gaussian(start, Eigen::Matrix3d::Identity() * 1e-4);
  mcl.on_odometry(odom(0, 0, 0));
  EXPECT_TRUE(mcl.on_laser(office_scan(start)));
  mcl.on_odometry(odom(0.1, 0, 0));
  EXPECT_FALSE(mcl.on_laser(office_scan(start)));
  mcl.on_odometry(odom(0.1, 0, 0.31));
  EXPECT_TRUE(mcl.on_laser(office_scan(start)));
  mcl.on_odometry(odom(0.31, 0, 0.31));
  EXPECT_TRUE(mcl.on_laser(office_scan(start)));
  EXPECT_EQ(mcl.update_count(), 3u);
}

// The cost figures (ns per particle-beam) divide by the beams weighed, not
// by the scan's readings: invalid ones never count, max-range ones only for
// the beam model (which weighs them), and a skipped update keeps the count.
TEST(Mcl, CountsTheBeamsItWeighed) {
  const world::Pose2 start(7, 2, 0);
  world::LaserScan scan = office_scan(start);
  const std::size_t n = scan.ranges.size();
  ASSERT_GT(n, 40u);
  for (std::size_t i = 0; i < n; i += 4) scan.ranges[i] = NAN;                // every 4th: invalid
  for (std::size_t i = 1; i < n; i += 4) scan.ranges[i] = scan.range_max;     // every 4th: no return
  auto count_of = [&](const char* model, int max_beams) {
    MclConfig c = small_config();
    c.laser_model = model;
    c.likelihood_field.max_beams = c.beam.max_beams = max_beams;
    c.beam.table_angles = 16;  // a small expected-range table: the count is what is tested
    Mcl mcl(c, office_grid(), 3);
    mcl.initialize_gaussian(start, Eigen::Matrix3d::Identity() * 1e-4);
    mcl.on_odometry(odom(0, 0, 0));
    EXPECT_TRUE(mcl.on_laser(scan));
    const std::size_t first = mcl.last_beam_count();
    world::LaserScan none = scan;
    for (auto& r : none.ranges) r = NAN;
    EXPECT_FALSE(mcl.on_laser(none));  // no motion: skipped, the count stays
    EXPECT_EQ(mcl.last_beam_count(), first);
    return first;
  };
  const std::size_t quarter = (n + 3) / 4;
  EXPECT_EQ(count_of("likelihood_field", 0), n - 2 * quarter);
  EXPECT_EQ(count_of("beam", 0), n - quarter);
  // 8 selected beams at indices 0, (n-1)/7, ...: those on an invalid index drop out.
  std::size_t valid_of_8 = 0, returns_of_8 = 0;
  for (int k = 0; k < 8; ++k) {
    const std::size_t i = static_cast<std::size_t>(std::llround(k * (n - 1) / 7.0));
    valid_of_8 += i % 4 != 0;
    returns_of_8 += i % 4 > 1;
  }
  ASSERT_LT(returns_of_8, 8u);
  EXPECT_EQ(count_of("likelihood_field", 8), returns_of_8);
  EXPECT_EQ(count_of("beam", 8), valid_of_8);
}

TEST(Mcl, TemperedWhileGlobalNotWhileTracking) {
  const world::Pose2 start(7, 2, 0.2);
  Mcl global(small_config(), office_grid(), 9);
  global.initialize_global();
  ASSERT_TRUE(global.on_laser(office_scan(start)));
  EXPECT_LT(global.last_tempering(), 0.5);  // 2000 uniform particles, 60 beams
  Mcl tracking(small_config(), office_grid(), 9);
  tracking.initialize_gaussian(start, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  ASSERT_TRUE(tracking.on_laser(office_scan(start)));
  EXPECT_EQ(tracking.last_tempering(), 1.0);
}

// A tracked cluster and a scan it cannot explain: when the uniform samples the
// last resampling injected would take most of the weight, the scan is
// tempered although one compact hypothesis is tracked (injected_samples_win);
// when the cluster explains the scan, it is not.
double tempering_with_injected_samples(const world::Pose2& cluster, const world::Pose2& truth) {
  MclConfig c = small_config();
  c.kld.enabled = false;             // 2000 particles throughout
  c.recovery.random_fraction = 0.5;  // every resampling injects 1000 uniform samples
  Mcl mcl(c, office_grid(), 4);
  mcl.initialize_gaussian(cluster, Eigen::Vector3d(0.0004, 0.0004, 0.0001).asDiagonal());
  mcl.on_odometry(odom(0.0, 0.0, 0.0));
  EXPECT_TRUE(mcl.on_laser(office_scan(truth)));  // first scan: nothing injected yet
  // 0.3 m ahead: resample (injecting), move, weigh.
  mcl.on_odometry(odom(0.3, 0.0, 0.0));
  const world::Pose2 moved = truth.compose(world::Pose2(0.3, 0.0, 0.0));
  EXPECT_TRUE(mcl.on_laser(office_scan(moved)));
  return mcl.last_tempering();
}

TEST(Mcl, InjectedSamplesThatWouldWinTemperTheScan) {
  const world::Pose2 truth(7, 2, 0.2);
  // Every end point of a cluster 40 m off the map reads "far": any injected
  // sample on the map explains the scan better.
  EXPECT_LT(tempering_with_injected_samples(world::Pose2(-40, -40, 0.2), truth), 1.0);
  EXPECT_EQ(tempering_with_injected_samples(truth, truth), 1.0);
}

TEST(Mcl, EstimateFollowsOdometryBetweenUpdates) {
  MclConfig c = small_config();
  Mcl mcl(c, office_grid(), 4);
  mcl.initialize_gaussian(world::Pose2(7, 2, M_PI / 2), Eigen::Matrix3d::Zero());
  mcl.on_odometry(odom(10, 10, 0));
  // 5 cm forward in the odometry frame: below update_min_d, not applied to
  // the particles, but the estimate moves 5 cm along the robot's heading.
  mcl.on_odometry(odom(10.05, 10, 0));
  EXPECT_THAT(mcl.estimate().pose, PoseNear(world::Pose2(7, 2.05, M_PI / 2), 1e-9));
  EXPECT_NEAR(mcl.xs()[0], 7.0, 1e-12);
  EXPECT_NEAR(mcl.mean_sample_distance({7, 5.05}), 3.0, 1e-9);
}

TEST(Mcl, HookMultipliesWeights) {
  Mcl mcl(small_config(), office_grid(), 5);
  mcl.initialize_global();
  // Rules out the west half; the rest keeps equal weights.
  mcl.apply_log_likelihood([](const world::Pose2& p) { return p.x < 10.0 ? -INFINITY : -3.0; });
  const std::vector<double> w = mcl.weights();
  double east = 0;
  std::size_t east_count = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (mcl.xs()[i] < 10.0) {
      EXPECT_EQ(w[i], 0.0);
    } else {
      east += w[i];
      ++east_count;
    }
  }
  EXPECT_NEAR(east, 1.0, 1e-9);
  EXPECT_NEAR(mcl.effective_sample_size(), static_cast<double>(east_count), 1e-6);
  EXPECT_EQ(mcl.collapse_count(), 0u);
}

TEST(Mcl, HookSeesPosesMovedByTheLatestOdometry) {
  Mcl mcl(small_config(), office_grid(), 10);
  mcl.initialize_gaussian(world::Pose2(7, 2, M_PI / 2), Eigen::Matrix3d::Zero());
  mcl.on_odometry(odom(0, 0, 0));
  mcl.on_odometry(odom(0.05, 0, 0));  // below update_min_d
  world::Pose2 seen;
  mcl.apply_log_likelihood([&](const world::Pose2& p) {
    seen = p;
    return 0.0;
  });
  EXPECT_THAT(seen, PoseNear(world::Pose2(7, 2.05, M_PI / 2), 1e-9));
}

TEST(Mcl, CollapseIsDetectedAndRecoveredByUniformSamples) {
  Mcl mcl(small_config(), office_grid(), 6);
  const world::Pose2 start(7, 2, 0);
  mcl.initialize_gaussian(start, Eigen::Matrix3d::Identity() * 1e-4);
  mcl.apply_log_likelihood([](const world::Pose2&) { return NAN; });
  EXPECT_EQ(mcl.collapse_count(), 1u);
  EXPECT_NEAR(mcl.effective_sample_size(), 2000.0, 1e-6);  // weights untouched
  EXPECT_EQ(mcl.random_sample_probability(), 1.0);
  mcl.on_odometry(odom(0, 0, 0));
  ASSERT_TRUE(mcl.on_laser(office_scan(start)));
  // The resampling drew uniform samples: they spread over the office.
  double min_x = 1e9, max_x = -1e9;
  for (double x : mcl.xs()) min_x = std::min(min_x, x), max_x = std::max(max_x, x);
  EXPECT_LT(min_x, 3.0);
  EXPECT_GT(max_x, 15.0);
}

// A crowd is not a kidnapping (RecoveryParams::occlusion_margin): turning
// in place at a known pose, then scans with people 0.4 m in front of the
// laser on a third of the beams, then scans from elsewhere in the office.
// Augmented MCL reads the crowd as a kidnapping only when every beam counts.
// Over seeds 1-40, since one seed is one realisation of the motion noise.
TEST(Mcl, ACrowdIsNotAKidnappingButAWrongPoseIs) {
  auto run = [](double margin, bool crowd, std::uint64_t seed) {
    MclConfig c = small_config();
    c.recovery.occlusion_margin = margin;
    Mcl mcl(c, office_grid(), seed);
    const world::Pose2 start(7, 2, 0);
    mcl.initialize_gaussian(start, Eigen::Matrix3d::Identity() * 1e-4);
    double heading = 0.0;
    auto turn_and_scan = [&](const world::LaserScan& scan) {
      heading += 0.2;
      mcl.on_odometry(odom(0, 0, heading));
      mcl.on_laser(scan);
    };
    mcl.on_odometry(odom(0, 0, 0));
    mcl.on_laser(office_scan(start));
    for (int k = 0; k < 20; ++k) turn_and_scan(office_scan(world::Pose2(7, 2, heading + 0.2)));
    // Tracked: augmented MCL's level on this turn in place is 0.025-0.026 in
    // every seed (its fast and slow averages part a little); twice that at most.
    EXPECT_LT(mcl.random_sample_probability(), 0.05) << "seed " << seed << ": tracked before";
    double worst = 0.0;
    std::size_t occluded_before = mcl.occluded_update_count();
    for (int k = 0; k < 10; ++k) {
      world::LaserScan scan = crowd ? office_scan(world::Pose2(7, 2, heading + 0.2))
                                    : office_scan(world::Pose2(14, 6, heading + 0.2));
      if (crowd)
        for (std::size_t i = 0; i < scan.ranges.size(); i += 3)
          if (scan.ranges[i] > 1.0f) scan.ranges[i] = 0.4f;
      turn_and_scan(scan);
      worst = std::max(worst, mcl.random_sample_probability());
    }
    return std::make_pair(worst, mcl.occluded_update_count() - occluded_before);
  };
  constexpr int kSeeds = 40;
  int crowd_calm = 0, crowd_fully_occluded = 0, all_beams_alarmed = 0, wrong_pose_alarmed = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto crowd = run(0.3, true, seed);
    crowd_calm += crowd.first < 0.1;
    crowd_fully_occluded += crowd.second == 10;  // every crowded scan left its short beams out
    all_beams_alarmed += run(0.0, true, seed).first > 0.3;
    wrong_pose_alarmed += run(0.3, false, seed).first > 0.2;
  }
  std::printf("[ figures  ] of %d seeds: the crowd stays below 0.1 with the rule in %d (every crowded scan's "
              "short beams left out in %d), above 0.3 with every beam counted in %d; a wrong pose above 0.2 in %d\n",
              kSeeds, crowd_calm, crowd_fully_occluded, all_beams_alarmed, wrong_pose_alarmed);
  // Measured, seeds 1-40 (motion model on the ziggurat; the polar draws in
  // brackets): calm 20 (27), every beam counted 40 (40), wrong pose 39 (39).
  // Where the crowd is not calm, uniform samples that fit the crowded scans
  // take weight, the tracked samples stop being one compact hypothesis, and
  // the rule lets go (it classifies beams only around one): issue 17's note.
  // The bounds: the rule calms the crowd in a share of seeds clearly above
  // none (every beam counted: 0 of 40); at a true share of one half, fewer
  // than 15 of 40 has probability 0.04. A wrong pose alarms in at least 90%.
  EXPECT_GE(crowd_calm, 15);
  EXPECT_GE(crowd_fully_occluded, 15);
  EXPECT_EQ(all_beams_alarmed, kSeeds) << "with every beam counted the crowd reads as a kidnapping";
  EXPECT_GE(wrong_pose_alarmed, 36) << "a wrong pose must still start recovery";
}

// The tracking field (LikelihoodFieldParams::tracking_hit_stddev) weighs
// only while one compact hypothesis is tracked and its weights keep enough
// samples effective: a global start is weighed as by the default field
// alone, a tracked one as by the sharp field alone, bit for bit, and one
// whose sharp weights would fall on too few samples as by the default one.
TEST(Mcl, TheTrackingFieldWeighsOnlyATrackedHypothesis) {
  const MclConfig both = small_config();  // the default field and the tracking one
  MclConfig wide = both;
  wide.likelihood_field.tracking_hit_stddev = 0.0;
  MclConfig sharp = wide;
  sharp.likelihood_field.hit_stddev = both.likelihood_field.tracking_hit_stddev;
  sharp.likelihood_field.random_weight = both.likelihood_field.tracking_random_weight;
  const world::Pose2 start(7, 2, 0);
  auto first_update = [&](const MclConfig& c, bool global) {
    Mcl mcl(c, office_grid(), 4);
    if (global)
      mcl.initialize_global();
    else
      mcl.initialize_gaussian(start, Eigen::Matrix3d::Identity() * 1e-3);
    mcl.on_odometry(odom(0, 0, 0));
    EXPECT_TRUE(mcl.on_laser(office_scan(start)));
    return std::make_pair(mcl.weights(), mcl.last_update_used_tracking_field());
  };
  const auto global = first_update(both, true);
  EXPECT_FALSE(global.second);
  EXPECT_EQ(global.first, first_update(wide, true).first);
  EXPECT_NE(global.first, first_update(sharp, true).first);
  const auto tracked = first_update(both, false);
  EXPECT_TRUE(tracked.second);
  EXPECT_EQ(tracked.first, first_update(sharp, false).first);
  EXPECT_NE(tracked.first, first_update(wide, false).first);
  EXPECT_FALSE(first_update(wide, false).second) << "no tracking field, none used";
  MclConfig strict = both;
  strict.likelihood_field.tracking_min_ess_fraction = 1.0;  // more effective samples than its weights leave
  const auto impoverished = first_update(strict, false);
  EXPECT_FALSE(impoverished.second);
  EXPECT_EQ(impoverished.first, first_update(wide, false).first);
}

TEST(Mcl, SameSeedSameParticlesBitForBit) {
  auto run = [](std::uint64_t seed, int threads) {
    MclConfig c = small_config();
    c.threads = threads;
    Mcl mcl(c, office_grid(), seed);
    mcl.initialize_global();
    mcl.on_odometry(odom(0, 0, 0));
    for (int k = 0; k < 4; ++k) {
      mcl.on_odometry(odom(0.2 * (k + 1), 0, 0));
      mcl.on_laser(office_scan(world::Pose2(7 + 0.2 * k, 2, 0)));
    }
    return std::vector<double>(mcl.xs().begin(), mcl.xs().end());
  };
  const std::vector<double> a = run(7, 1);
  EXPECT_EQ(a, run(7, 1));
  EXPECT_EQ(a, run(7, 2));  // the parallel sensor update changes nothing
  EXPECT_NE(a, run(8, 1));
}

TEST(Mcl, InvalidConfigAndMapRejected) {
  MclConfig c = small_config();
  c.laser_model = "sonar";
  EXPECT_THROW(Mcl(c, office_grid(), 1), std::invalid_argument);
  auto full = std::make_shared<world::OccupancyGrid>(4, 4, 0.1, Eigen::Vector2d(0, 0), world::OccupancyGrid::kOccupied);
  EXPECT_THROW(Mcl(small_config(), full, 1), std::invalid_argument);
}

}  // namespace
}  // namespace localization
