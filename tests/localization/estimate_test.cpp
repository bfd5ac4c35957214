#include "localization/estimate.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <random>

#include "matchers.h"
#include "localization/particle_summary.h"
#include "localization/particles.h"
#include "world/random.h"

namespace localization {
namespace {

using testing_util::PoseNear;

void add(ParticleSet& p, double x, double y, double theta, double log_weight) {
  p.x.push_back(x);
  p.y.push_back(y);
  p.theta.push_back(theta);
  p.log_weight.push_back(log_weight);
}

TEST(Estimate, TwoBlobsHeavierWins) {
  ParticleSet p;
  // Blob A around (1, 1, 0) with 30% of the weight, blob B around (5, 2,
  // 1.0) with 70%: four particles each at +-0.1 m.
  for (double dx : {-0.1, 0.1})
    for (double dy : {-0.1, 0.1}) {
      add(p, 1 + dx, 1 + dy, 0.0, std::log(0.3 / 4));
      add(p, 5 + dx, 2 + dy, 1.0, std::log(0.7 / 4));
    }
  const Estimate e = estimate_from_particles(p, 0.5, 0.5);
  ASSERT_EQ(e.clusters.size(), 2u);
  EXPECT_THAT(e.pose, PoseNear(world::Pose2(5, 2, 1.0), 1e-9));
  EXPECT_NEAR(e.clusters[0].weight, 0.7, 1e-9);
  EXPECT_THAT(e.clusters[1].mean, PoseNear(world::Pose2(1, 1, 0.0), 1e-9));
  EXPECT_NEAR(e.clusters[1].weight, 0.3, 1e-9);
  // Each blob: x and y at +-0.1 with equal weights -> variance 0.01, no correlation.
  EXPECT_NEAR(e.covariance(0, 0), 0.01, 1e-9);
  EXPECT_NEAR(e.covariance(1, 1), 0.01, 1e-9);
  EXPECT_NEAR(e.covariance(0, 1), 0.0, 1e-9);
  EXPECT_NEAR(e.covariance(2, 2), 0.0, 1e-9);
}

TEST(Estimate, CircularMeanAcrossPlusMinusPi) {
  ParticleSet p;
  // Headings pi - 0.1 and -pi + 0.1: the mean is pi (not 0), the spread 0.1.
  add(p, 0, 0, M_PI - 0.1, std::log(0.5));
  add(p, 0, 0, -M_PI + 0.1, std::log(0.5));
  const Estimate e = estimate_from_particles(p, 0.5, 0.5);
  ASSERT_EQ(e.clusters.size(), 1u);  // neighbouring heading bins across the wrap
  EXPECT_NEAR(std::abs(e.pose.theta), M_PI, 1e-9);
  // Mean resultant length cos(0.1): variance -2 ln cos(0.1) ~ 0.01003.
  EXPECT_NEAR(e.covariance(2, 2), -2.0 * std::log(std::cos(0.1)), 1e-9);
}

TEST(Estimate, WrappedNormalHeadingVariance) {
  ParticleSet p;
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20000; ++i) add(p, 0, 0, world::normalize_angle(M_PI + 0.2 * world::standard_normal(rng)), 0.0);
  p.normalize();
  const Cluster c = weighted_statistics(p, p.weights(), {});
  EXPECT_NEAR(std::abs(c.mean.theta), M_PI, 0.01);
  EXPECT_NEAR(c.covariance(2, 2), 0.04, 0.002);
}

TEST(Estimate, EmptySetGivesNoClusters) {
  EXPECT_TRUE(estimate_from_particles(ParticleSet{}, 0.5, 0.5).clusters.empty());
}

// The grouping depends on the poses alone: made under one set of weights,
// it gives the estimate of other weights of the same poses, bit for bit.
TEST(Estimate, ClustersOfThePosesServeOtherWeights) {
  std::mt19937_64 rng(9);
  ParticleSet p;
  for (int i = 0; i < 600; ++i)
    add(p, (i % 2) * 3.0 + 0.3 * world::standard_normal(rng), 0.3 * world::standard_normal(rng),
        world::normalize_angle(0.3 * world::standard_normal(rng)), 0.0);
  p.normalize();
  const ClusterMembers members = cluster_members(p, 0.5, 0.2);
  ASSERT_GE(members.size(), 2u);  // the two blobs (and a few strays between)
  for (std::size_t i = 0; i < p.size(); ++i) p.log_weight[i] = -0.01 * static_cast<double>(i % 7) - (i % 2);
  p.normalize();
  const Estimate fresh = estimate_from_particles(p, 0.5, 0.2);
  const Estimate reused = estimate_from_clusters(p, members);
  ASSERT_EQ(reused.clusters.size(), fresh.clusters.size());
  for (std::size_t c = 0; c < fresh.clusters.size(); ++c) {
    EXPECT_EQ(std::memcmp(&reused.clusters[c].weight, &fresh.clusters[c].weight, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&reused.clusters[c].mean, &fresh.clusters[c].mean, sizeof(world::Pose2)), 0);
    EXPECT_TRUE(reused.clusters[c].covariance == fresh.clusters[c].covariance);
  }
  EXPECT_GT(fresh.clusters[0].weight, 0.5);  // the even blob weighs more now
  EXPECT_TRUE(estimate_from_clusters(ParticleSet{}, {}).clusters.empty());
  // The headings' cos and sin handed in: the same bits as taken per particle.
  const Headings headings = headings_of(p);
  const Estimate given = estimate_from_clusters(p, members, &headings);
  const Estimate taken = estimate_from_clusters(p, members);
  ASSERT_EQ(given.clusters.size(), taken.clusters.size());
  for (std::size_t c = 0; c < given.clusters.size(); ++c) {
    EXPECT_EQ(std::memcmp(&given.clusters[c].mean.theta, &taken.clusters[c].mean.theta, sizeof(double)), 0) << c;
    EXPECT_TRUE(given.clusters[c].covariance == taken.clusters[c].covariance) << c;
  }
}

// The grouping written the plain way (std::floor, std::map, union-find by
// pairs): the bins, the clusters, their order and their members.
ClusterMembers plain_cluster_members(const ParticleSet& p, double bin_xy, double bin_theta) {
  const long theta_bins = std::max(1L, static_cast<long>(std::ceil(2.0 * M_PI / bin_theta - 1e-9)));
  std::map<std::array<long, 3>, std::size_t> bin_of_key;
  std::vector<std::array<long, 3>> keys;
  std::vector<std::size_t> bin(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::array<long, 3> k{static_cast<long>(std::floor(p.x[i] / bin_xy)), static_cast<long>(std::floor(p.y[i] / bin_xy)),
                                static_cast<long>(std::floor((p.theta[i] + M_PI) / bin_theta)) % theta_bins};
    auto [at, added] = bin_of_key.emplace(k, keys.size());
    if (added) keys.push_back(k);
    bin[i] = at->second;
  }
  std::vector<std::size_t> label(keys.size());
  std::iota(label.begin(), label.end(), std::size_t{0});
  // Joined until nothing changes: every bin takes the smallest label of its occupied neighbours.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t b = 0; b < keys.size(); ++b)
      for (long dx = -1; dx <= 1; ++dx)
        for (long dy = -1; dy <= 1; ++dy)
          for (long dt = -1; dt <= 1; ++dt) {
            const auto n = bin_of_key.find({keys[b][0] + dx, keys[b][1] + dy, (keys[b][2] + dt + theta_bins) % theta_bins});
            if (n == bin_of_key.end() || label[n->second] == label[b]) continue;
            label[b] = label[n->second] = std::min(label[b], label[n->second]);
            changed = true;
          }
  }
  std::map<std::size_t, std::size_t> cluster_of_label;
  ClusterMembers members;
  for (std::size_t i = 0; i < p.size(); ++i) {
    auto [at, added] = cluster_of_label.emplace(label[bin[i]], members.size());
    if (added) members.emplace_back();
    members[at->second].push_back(i);
  }
  return members;
}

TEST(Estimate, ClusterMembersAreThePlainGroupingsOnTrackedGlobalAndOddSets) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int set = 0; set < 60; ++set) {
    ParticleSet p;
    const int kind = set % 4;
    for (int i = 0; i < 1500; ++i) {
      if (kind == 0)  // tracking: one blob, headings across +-pi
        add(p, 3.0 + 0.2 * world::standard_normal(rng), -1.0 + 0.2 * world::standard_normal(rng),
            world::normalize_angle(M_PI + 0.3 * world::standard_normal(rng)), 0.0);
      else if (kind == 1)  // global: the whole of a 20 x 10 m map, negative coordinates too
        add(p, 10.0 * uniform(rng), 5.0 * uniform(rng), M_PI * uniform(rng), 0.0);
      else if (kind == 2)  // on the bins' edges: whole multiples of the bin sizes, and -0
        add(p, 0.5 * std::round(8.0 * uniform(rng)), i % 5 == 0 ? -0.0 : 0.5 * std::round(8.0 * uniform(rng)),
            -M_PI + (M_PI / 6.0) * std::round(6.0 * (uniform(rng) + 1.0)), 0.0);
      else  // headings outside [-pi, pi) (a set not yet normalised)
        add(p, 2.0 * uniform(rng), 2.0 * uniform(rng), 12.0 * uniform(rng), 0.0);
    }
    for (const auto& [xy, theta] : {std::pair{0.5, 0.5235987756}, std::pair{0.25, 0.2}, std::pair{1.0, 7.0}}) {
      const ClusterMembers fast = cluster_members(p, xy, theta);
      EXPECT_EQ(fast, plain_cluster_members(p, xy, theta)) << "set " << set << ", bins " << xy << " m, " << theta << " rad";
    }
  }
}

// The covariance as Eigen writes it: the sum of w (d d^T) per particle.
Eigen::Matrix3d eigen_covariance(const ParticleSet& p, const std::vector<double>& w, const std::vector<std::size_t>& ids,
                                 const Cluster& c) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t i : ids) {
    const Eigen::Vector3d d(p.x[i] - c.mean.x, p.y[i] - c.mean.y, world::angle_difference(p.theta[i], c.mean.theta));
    m += w[i] * d * d.transpose();
  }
  return m / c.weight;
}

TEST(Estimate, WeightedStatisticsHaveEigensCovarianceBits) {
  std::mt19937_64 rng(5);
  for (int set = 0; set < 40; ++set) {
    ParticleSet p;
    for (int i = 0; i < 700; ++i)
      add(p, 2.0 + 0.4 * world::standard_normal(rng), -3.0 + 0.1 * world::standard_normal(rng),
          world::normalize_angle((set % 2 ? M_PI : 0.0) + 0.5 * world::standard_normal(rng)),
          -0.3 * std::abs(world::standard_normal(rng)));
    p.normalize();
    const std::vector<double> w = p.weights();
    std::vector<std::size_t> some, all(p.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    for (std::size_t i = 0; i < p.size(); i += 1 + i % 3) some.push_back(i);
    for (const auto* ids : {&all, &some}) {
      const Cluster c = weighted_statistics(p, w, *ids == all ? std::vector<std::size_t>{} : *ids);
      const Eigen::Matrix3d expected = eigen_covariance(p, w, *ids, c);
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) {
          if (r == 2 && k == 2) continue;  // the heading's variance is -2 ln R, not the sum
          EXPECT_EQ(std::memcmp(&c.covariance(r, k), &expected(r, k), sizeof(double)), 0)
              << "set " << set << " entry " << r << k << ": " << c.covariance(r, k) << " vs " << expected(r, k);
        }
    }
  }
}

// The heaviest cluster's weight and position variance, by the short way:
// estimate_from_clusters' bits, for blobs of any weights, ties included
// (the first of equal clusters, as the stable sort keeps it).
TEST(Estimate, HeaviestClusterHasTheFullEstimatesBits) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    ParticleSet p;
    const int blobs = 1 + trial % 4;
    for (int i = 0; i < 400; ++i)
      add(p, (i % blobs) * 3.0 + 0.2 * world::standard_normal(rng), 0.25 * world::standard_normal(rng),
          world::normalize_angle(3.0 * world::uniform01(rng)), trial % 5 == 0 ? 0.0 : -2.0 * world::uniform01(rng));
    p.normalize();
    const ClusterMembers members = cluster_members(p, 0.5, 0.2);
    const Estimate full = estimate_from_clusters(p, members);
    const HeaviestCluster h = heaviest_cluster(p, p.weights(), members);
    ASSERT_FALSE(full.clusters.empty());
    const double variance = full.clusters.front().covariance(0, 0) + full.clusters.front().covariance(1, 1);
    EXPECT_EQ(std::memcmp(&h.weight, &full.clusters.front().weight, sizeof(double)), 0) << "trial " << trial;
    EXPECT_EQ(std::memcmp(&h.position_variance, &variance, sizeof(double)), 0) << "trial " << trial;
  }
  // Two clusters of equal weight: the first is the heaviest, as in the estimate.
  ParticleSet twins;
  add(twins, 0.0, 0.0, 0.0, 0.0);
  add(twins, 0.1, 0.0, 0.0, 0.0);
  add(twins, 5.0, 5.0, 0.0, 0.0);
  add(twins, 5.0, 5.3, 0.0, 0.0);
  twins.normalize();
  const ClusterMembers m = cluster_members(twins, 0.5, 0.2);
  ASSERT_EQ(m.size(), 2u);
  const HeaviestCluster h = heaviest_cluster(twins, twins.weights(), m);
  EXPECT_DOUBLE_EQ(h.position_variance, 0.05 * 0.05);  // the first pair: x 0 and 0.1
  EXPECT_EQ(heaviest_cluster(twins, twins.weights(), {}).weight, 0.0);
}

// The summary kept between scans gives a fresh computation's bits, and
// follows any change of the particles (none has to be announced).
TEST(ParticleSummary, SameBitsAsComputedAfreshAndFollowsChanges) {
  std::mt19937_64 rng(5);
  ParticleSet p;
  for (int i = 0; i < 3000; ++i)
    add(p, (i % 3) * 4.0 + 0.3 * world::standard_normal(rng), 0.3 * world::standard_normal(rng),
        world::normalize_angle(0.2 * world::standard_normal(rng) + (i % 3)), 0.0);
  p.normalize();
  ParticleSummary summary;
  const world::Pose2 motion(0.12, -0.03, 0.05);
  const Eigen::Vector2d reference(3.9, 0.1);
  auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  auto check = [&] {
    const Estimate fresh = estimate_from_particles(p, 0.5, 0.2);
    const Estimate& kept = summary.estimate(p, 0.5, 0.2);
    ASSERT_EQ(kept.clusters.size(), fresh.clusters.size());
    for (std::size_t c = 0; c < fresh.clusters.size(); ++c) {
      EXPECT_TRUE(same(kept.clusters[c].weight, fresh.clusters[c].weight));
      EXPECT_TRUE(same(kept.clusters[c].mean.x, fresh.clusters[c].mean.x));
      EXPECT_TRUE(same(kept.clusters[c].mean.theta, fresh.clusters[c].mean.theta));
      EXPECT_TRUE(kept.clusters[c].covariance == fresh.clusters[c].covariance);
    }
    // Mcl::mean_sample_distance as it was written before the summary, with
    // the filter's sin, cos and exp (world/portable_math.h) for Pose2's.
    double sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      double s, c;
      world::portable_sincos(p.theta[i], s, c);
      const Eigen::Vector2d moved(p.x[i] + c * motion.x - s * motion.y, p.y[i] + s * motion.x + c * motion.y);
      sum += world::portable_exp(p.log_weight[i]) * (moved - reference).norm();
    }
    EXPECT_TRUE(same(summary.mean_sample_distance(p, motion, reference), sum));
    EXPECT_EQ(summary.members(p, 0.5, 0.2), cluster_members(p, 0.5, 0.2));
    EXPECT_TRUE(same(summary.effective_sample_size(p), p.effective_sample_size()));
    EXPECT_EQ(summary.weights(p), p.weights());
    const Headings& h = summary.headings(p);
    ASSERT_EQ(h.cos.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      double s, c;
      world::portable_sincos(p.theta[i], s, c);
      ASSERT_TRUE(same(h.cos[i], c)) << i;
      ASSERT_TRUE(same(h.sin[i], s)) << i;
    }
  };
  check();
  check();  // kept
  p.log_weight[17] -= 1.0;  // a weight changes
  p.normalize();
  check();
  p.theta[5] = world::normalize_angle(p.theta[5] + 1.0);  // a heading changes
  check();
  p.theta[9] = 4.0;  // headings Pose2 would normalise (other bits, other cos and sin)
  p.theta[10] = -0.0;
  p.theta[11] = M_PI;
  check();
  add(p, 20.0, 20.0, 0.0, -1.0);  // the set grows
  p.normalize();
  check();
}

// Two samples of equal weight 1 m apart: mean halfway, spread
// sqrt(var x) = 0.5 m. A third (uniform, not kept) does not count.
TEST(CompactMean, MeanOfTheKeptSamplesWhenTheirSpreadIsSmall) {
  ParticleSet p;
  p.resize(3);
  p.x = {0.0, 1.0, 20.0};
  p.y = {2.0, 2.0, 20.0};
  p.theta = {0.2, 0.2, -3.0};
  p.set_uniform_weights();
  const std::optional<world::Pose2> m = compact_mean(p, 2, 1.0);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(m->x, 0.5, 1e-12);
  EXPECT_NEAR(m->y, 2.0, 1e-12);
  EXPECT_NEAR(m->theta, 0.2, 1e-12);
  EXPECT_FALSE(compact_mean(p, 2, 0.5).has_value());  // spread 0.5 is not below 0.5
  const Headings h = headings_of(p);
  EXPECT_EQ(compact_mean(p, 2, 1.0, &h)->theta, m->theta);  // the same bits
  p.log_weight = {-INFINITY, -INFINITY, 0.0};
  EXPECT_FALSE(compact_mean(p, 2, 1.0).has_value());  // the kept ones weigh nothing
}

}  // namespace
}  // namespace localization
