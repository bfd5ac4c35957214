#include "localization/estimate.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "localization/particles.h"

namespace localization {

Cluster weighted_statistics(const ParticleSet& p, const std::vector<double>& w,
                            const std::vector<std::size_t>& indices) {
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
    sc += w[i] * std::cos(p.theta[i]);
    ss += w[i] * std::sin(p.theta[i]);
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
struct BinHash {
  std::size_t operator()(const BinKey& k) const {
    return std::hash<long>()(k.x * 73856093L ^ k.y * 19349663L ^ k.t * 83492791L);
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Estimate estimate_from_particles(const ParticleSet& p, double bin_xy, double bin_theta) {
  Estimate e;
  if (p.size() == 0) return e;
  const std::vector<double> w = p.weights();
  const long theta_bins = std::max(1L, static_cast<long>(std::ceil(2.0 * M_PI / bin_theta - 1e-9)));
  std::unordered_map<BinKey, std::size_t, BinHash> bin_of_key;
  std::vector<BinKey> keys;
  std::vector<std::size_t> bin_of_particle(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long t = static_cast<long>(std::floor((p.theta[i] + M_PI) / bin_theta)) % theta_bins;
    const BinKey k{static_cast<long>(std::floor(p.x[i] / bin_xy)), static_cast<long>(std::floor(p.y[i] / bin_xy)), t};
    auto [it, inserted] = bin_of_key.emplace(k, keys.size());
    if (inserted) keys.push_back(k);
    bin_of_particle[i] = it->second;
  }
  // Join each bin with its occupied neighbours (union-find).
  std::vector<std::size_t> parent(keys.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t b = 0; b < keys.size(); ++b)
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dt = -1; dt <= 1; ++dt) {
          const BinKey n{keys[b].x + dx, keys[b].y + dy, (keys[b].t + dt + theta_bins) % theta_bins};
          const auto it = bin_of_key.find(n);
          if (it == bin_of_key.end()) continue;
          const std::size_t ra = find_root(parent, b), rb = find_root(parent, it->second);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
  std::unordered_map<std::size_t, std::size_t> cluster_of_root;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t root = find_root(parent, bin_of_particle[i]);
    auto [it, inserted] = cluster_of_root.emplace(root, members.size());
    if (inserted) members.emplace_back();
    members[it->second].push_back(i);
  }
  for (const auto& m : members) e.clusters.push_back(weighted_statistics(p, w, m));
  // Stable: equal weights keep their order of first appearance (deterministic).
  std::stable_sort(e.clusters.begin(), e.clusters.end(),
                   [](const Cluster& a, const Cluster& b) { return a.weight > b.weight; });
  e.pose = e.clusters.front().mean;
  e.covariance = e.clusters.front().covariance;
  return e;
}

}  // namespace localization
