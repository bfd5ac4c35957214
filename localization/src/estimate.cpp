#include "localization/estimate.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <cstdint>

#include "localization/particles.h"

namespace localization {

Cluster weighted_statistics(const ParticleSet& p, const std::vector<double>& w,
                            const std::vector<std::size_t>& indices, const Headings* headings) {
  std::vector<std::size_t> all;
  if (indices.empty()) {
    all.resize(p.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
  }
  const std::vector<std::size_t>& ids = indices.empty() ? all : indices;
  Cluster c;
  double sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (std::size_t i : ids) {
    c.weight += w[i];
    sx += w[i] * p.x[i];
    sy += w[i] * p.y[i];
    double s, cs;
    heading_sincos(headings, p.theta, i, s, cs);
    sc += w[i] * cs;
    ss += w[i] * s;
  }
  if (!(c.weight > 0.0)) return c;
  const double mx = sx / c.weight, my = sy / c.weight, mt = std::atan2(ss, sc);
  c.mean = world::Pose2(mx, my, mt);
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t i : ids) {
    const Eigen::Vector3d d(p.x[i] - mx, p.y[i] - my, world::angle_difference(p.theta[i], c.mean.theta));
    m += w[i] * d * d.transpose();
  }
  m /= c.weight;
  // Heading spread from the mean resultant length: exact for a wrapped
  // normal, and finite for headings spread around the whole circle.
  const double resultant = std::min(1.0, std::hypot(sc, ss) / c.weight);
  m(2, 2) = resultant > 0.0 ? -2.0 * std::log(resultant) : INFINITY;
  c.covariance = m;
  return c;
}

namespace {

struct BinKey {
  long x, y, t;
  bool operator==(const BinKey& o) const { return x == o.x && y == o.y && t == o.t; }
};

// Bin -> index, open addressing with linear probing: std::unordered_map
// allocated a node per bin and was most of the clustering's time. Only
// lookups depend on the hash, never the clusters or their order.
class BinIndex {
 public:
  explicit BinIndex(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    slots_.assign(capacity, kEmpty);
    mask_ = capacity - 1;
  }
  // The index of `k`, adding it as keys.size() when new.
  std::size_t insert(const BinKey& k, std::vector<BinKey>& keys) {
    for (std::size_t s = slot(k);; s = (s + 1) & mask_) {
      if (slots_[s] == kEmpty) {
        slots_[s] = keys.size();
        keys.push_back(k);
        return slots_[s];
      }
      if (keys[slots_[s]] == k) return slots_[s];
    }
  }
  // The index of `k`, or kEmpty.
  std::size_t find(const BinKey& k, const std::vector<BinKey>& keys) const {
    for (std::size_t s = slot(k);; s = (s + 1) & mask_) {
      if (slots_[s] == kEmpty || keys[slots_[s]] == k) return slots_[s];
    }
  }
  static constexpr std::size_t kEmpty = static_cast<std::size_t>(-1);

 private:
  std::size_t slot(const BinKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4FULL;
    h ^= static_cast<std::uint64_t>(k.t) * 0x165667B19E3779F9ULL;
    return static_cast<std::size_t>(h ^ (h >> 29)) & mask_;
  }
  std::vector<std::size_t> slots_;
  std::size_t mask_ = 0;
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Estimate estimate_from_particles(const ParticleSet& p, double bin_xy, double bin_theta) {
  return estimate_from_clusters(p, cluster_members(p, bin_xy, bin_theta));
}

ClusterMembers cluster_members(const ParticleSet& p, double bin_xy, double bin_theta) {
  if (p.size() == 0) return {};
  const long theta_bins = std::max(1L, static_cast<long>(std::ceil(2.0 * M_PI / bin_theta - 1e-9)));
  BinIndex bin_of_key(p.size());
  std::vector<BinKey> keys;
  std::vector<std::size_t> bin_of_particle(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long t = static_cast<long>(std::floor((p.theta[i] + M_PI) / bin_theta)) % theta_bins;
    const BinKey k{static_cast<long>(std::floor(p.x[i] / bin_xy)), static_cast<long>(std::floor(p.y[i] / bin_xy)), t};
    bin_of_particle[i] = bin_of_key.insert(k, keys);
  }
  // Join each bin with its occupied neighbours (union-find).
  std::vector<std::size_t> parent(keys.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t b = 0; b < keys.size(); ++b)
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dt = -1; dt <= 1; ++dt) {
          const BinKey n{keys[b].x + dx, keys[b].y + dy, (keys[b].t + dt + theta_bins) % theta_bins};
          const std::size_t other = bin_of_key.find(n, keys);
          if (other == BinIndex::kEmpty) continue;
          const std::size_t ra = find_root(parent, b), rb = find_root(parent, other);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
  // Clusters in the order of their first particle, members in index order.
  std::vector<std::size_t> cluster_of_root(keys.size(), BinIndex::kEmpty);
  ClusterMembers members;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t root = find_root(parent, bin_of_particle[i]);
    if (cluster_of_root[root] == BinIndex::kEmpty) {
      cluster_of_root[root] = members.size();
      members.emplace_back();
    }
    members[cluster_of_root[root]].push_back(i);
  }
  return members;
}

Estimate estimate_from_clusters(const ParticleSet& p, const ClusterMembers& members, const Headings* headings,
                                const std::vector<double>* weights) {
  Estimate e;
  if (p.size() == 0 || members.empty()) return e;
  const std::vector<double> computed = weights ? std::vector<double>{} : p.weights();
  const std::vector<double>& w = weights ? *weights : computed;
  for (const auto& m : members) e.clusters.push_back(weighted_statistics(p, w, m, headings));
  // Stable: equal weights keep their order of first appearance (deterministic).
  std::stable_sort(e.clusters.begin(), e.clusters.end(),
                   [](const Cluster& a, const Cluster& b) { return a.weight > b.weight; });
  e.pose = e.clusters.front().mean;
  e.covariance = e.clusters.front().covariance;
  return e;
}

HeaviestCluster heaviest_cluster(const ParticleSet& p, const std::vector<double>& w, const ClusterMembers& members) {
  HeaviestCluster h;
  const std::vector<std::size_t>* heaviest = nullptr;
  for (const auto& m : members) {
    double weight = 0.0;  // weighted_statistics' sum, in its order
    for (std::size_t i : m) weight += w[i];
    // The stable sort's front: the first of the largest.
    if (!heaviest || weight > h.weight) {
      h.weight = weight;
      heaviest = &m;
    }
  }
  if (!heaviest || !(h.weight > 0.0)) return h;
  // weighted_statistics' terms for x and y: its means, and its outer
  // product's diagonal ((w d) d, accumulated from zero), then divided.
  double sx = 0.0, sy = 0.0;
  for (std::size_t i : *heaviest) {
    sx += w[i] * p.x[i];
    sy += w[i] * p.y[i];
  }
  const double mx = sx / h.weight, my = sy / h.weight;
  double xx = 0.0, yy = 0.0;
  for (std::size_t i : *heaviest) {
    const double dx = p.x[i] - mx, dy = p.y[i] - my;
    xx += w[i] * dx * dx;
    yy += w[i] * dy * dy;
  }
  h.position_variance = xx / h.weight + yy / h.weight;
  return h;
}

}  // namespace localization
