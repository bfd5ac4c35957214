#pragma once
// The pose estimate from a weighted particle set: particles are binned in
// (x, y, theta), adjacent occupied bins form a cluster (a hypothesis, as in
// amcl), and the estimate is the heaviest cluster's weighted mean. Headings
// use circular statistics: the mean is the direction of the mean unit
// vector, the variance -2 ln R with R the mean resultant length.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "world/pose2.h"

namespace localization {

struct ParticleSet;
struct Headings;

struct Cluster {
  world::Pose2 mean;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // (x, y, theta): m^2, m*rad, rad^2
  double weight = 0.0;                                    // share of the total weight, (0, 1]
};

struct Estimate {
  world::Pose2 pose;                                      // the heaviest cluster's mean
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // the heaviest cluster's covariance
  std::vector<Cluster> clusters;                          // heaviest first
};

// Weighted mean and covariance of the particles `indices` (all when empty)
// with linear weights `weights`; weight is their sum. `headings`, when
// given, are headings_of(particles) (the same bits, without a sincos each).
Cluster weighted_statistics(const ParticleSet& particles, const std::vector<double>& weights,
                            const std::vector<std::size_t>& indices, const Headings* headings = nullptr);

// Clusters of bins of size bin_xy (m) x bin_theta (rad), 26-connected with
// heading wrap-around; an empty set gives an empty estimate.
Estimate estimate_from_particles(const ParticleSet& particles, double bin_xy, double bin_theta);

// The two halves of estimate_from_particles. Which particles form which
// cluster depends on the poses alone (clusters in the order of their first
// particle, members in index order), so one grouping serves two sets of
// weights of the same poses (the filter's prior and posterior).
using ClusterMembers = std::vector<std::vector<std::size_t>>;
ClusterMembers cluster_members(const ParticleSet& particles, double bin_xy, double bin_theta);
// The estimate from `members` (of these poses) under the particles' weights:
// estimate_from_particles's bits.
// `weights`, when given, are particles.weights() (and `headings` headings_of(particles)).
Estimate estimate_from_clusters(const ParticleSet& particles, const ClusterMembers& members,
                                const Headings* headings = nullptr, const std::vector<double>* weights = nullptr);

// The heaviest cluster's weight and position variance (covariance (0, 0) +
// (1, 1)), the bits estimate_from_clusters(particles, members) gives them,
// from the linear `weights` (particles.weights()): the filter's check of
// one compact hypothesis needs no other cluster's figures and no heading's.
// Weight 0 when there are no clusters.
struct HeaviestCluster {
  double weight = 0.0;
  double position_variance = 0.0;
};
HeaviestCluster heaviest_cluster(const ParticleSet& particles, const std::vector<double>& weights,
                                 const ClusterMembers& members);

// The weighted mean pose of `set`'s first `kept` samples when their
// position spread (root of the summed x and y variances) is below
// `max_spread` (metres): one compact hypothesis; nothing otherwise, or when
// their weights are all 0. `headings`: headings_of(set), or none (the same bits).
std::optional<world::Pose2> compact_mean(const ParticleSet& set, std::size_t kept, double max_spread,
                                         const Headings* headings = nullptr);

}  // namespace localization
