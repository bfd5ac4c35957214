#include "localization/estimate.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>

#include "localization/particles.h"
#include "world/cpu_features.h"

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
  // Eigen's m += (w d) d^T written out, entry (r, c) += (w d_r) d_c from
  // zero in the particles' order: its bits, in nine registers instead of a
  // 3 x 3 temporary per particle (tests/localization/estimate_test.cpp).
  double m00 = 0.0, m01 = 0.0, m02 = 0.0, m10 = 0.0, m11 = 0.0, m12 = 0.0, m20 = 0.0, m21 = 0.0, m22 = 0.0;
  const double mean_theta = c.mean.theta;
  for (std::size_t i : ids) {
    const double d0 = p.x[i] - mx, d1 = p.y[i] - my, d2 = world::angle_difference(p.theta[i], mean_theta);
    const double w0 = w[i] * d0, w1 = w[i] * d1, w2 = w[i] * d2;
    m00 += w0 * d0, m01 += w0 * d1, m02 += w0 * d2;
    m10 += w1 * d0, m11 += w1 * d1, m12 += w1 * d2;
    m20 += w2 * d0, m21 += w2 * d1, m22 += w2 * d2;
  }
  Eigen::Matrix3d m;
  m << m00, m01, m02, m10, m11, m12, m20, m21, m22;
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
// allocated a node per bin and was most of the clustering's time. Each slot
// keeps 32 bits of its key's hash beside the index, so a probe past another
// bin's slot reads no key: a global set's lookups are cache misses, one
// per slot read. Only lookups depend on the hash, never the clusters or
// their order.
class BinIndex {
 public:
  explicit BinIndex(std::size_t expected) {
    std::size_t capacity = 16;
    while (capacity < 2 * expected) capacity *= 2;
    // All bits set is an empty slot: one memset, not a store per slot (a
    // tenth of a tracked set's grouping).
    slots_.reset(new Slot[capacity]);
    std::memset(slots_.get(), 0xFF, capacity * sizeof(Slot));
    mask_ = capacity - 1;
  }
  // The index of `k`, adding it as keys.size() when new.
  std::size_t insert(const BinKey& k, std::vector<BinKey>& keys) {
    const std::uint64_t h = hash(k);
    const std::uint32_t tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t s = h & mask_;; s = (s + 1) & mask_) {
      Slot& slot = slots_[s];
      if (slot.index == kNoBin) {
        slot = {static_cast<std::uint32_t>(keys.size()), tag};
        keys.push_back(k);
        return slot.index;
      }
      if (slot.tag == tag && keys[slot.index] == k) return slot.index;
    }
  }
  // The index of `k`, or kEmpty.
  std::size_t find(const BinKey& k, const std::vector<BinKey>& keys) const {
    const std::uint64_t h = hash(k);
    const std::uint32_t tag = static_cast<std::uint32_t>(h >> 32);
    for (std::size_t s = h & mask_;; s = (s + 1) & mask_) {
      const Slot& slot = slots_[s];
      if (slot.index == kNoBin) return kEmpty;
      if (slot.tag == tag && keys[slot.index] == k) return slot.index;
    }
  }
  static constexpr std::size_t kEmpty = static_cast<std::size_t>(-1);

 private:
  static constexpr std::uint32_t kNoBin = 0xFFFFFFFFu;  // fewer bins than particles, and sets hold < 2^32
  struct Slot {
    std::uint32_t index;  // kNoBin: empty
    std::uint32_t tag;
  };
  static std::uint64_t hash(const BinKey& k) {
    // The fields' products mixed by splitmix64's finaliser: the tag's high
    // bits vary with every field's low ones.
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4FULL;
    h ^= static_cast<std::uint64_t>(k.t) * 0x165667B19E3779F9ULL;
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBULL;
    return h ^ (h >> 31);
  }
  std::unique_ptr<Slot[]> slots_;
  std::size_t mask_ = 0;
};

// Each particle's bin coordinates as whole doubles: floor(x / bin_xy),
// floor(y / bin_xy), floor((theta + pi) / bin_theta). The divisions were a
// third of a tracked set's grouping; with AVX2 four go at a time (vdivpd
// and vroundpd are IEEE's correctly rounded division and std::floor, the
// same values), else libm's floor after each.
void bin_coordinates_portable(const ParticleSet& p, double bin_xy, double bin_theta, std::size_t begin, double* bx,
                              double* by, double* bt) {
  for (std::size_t i = begin; i < p.size(); ++i) {
    bx[i] = std::floor(p.x[i] / bin_xy);
    by[i] = std::floor(p.y[i] / bin_xy);
    bt[i] = std::floor((p.theta[i] + M_PI) / bin_theta);
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("avx2"))) void bin_coordinates_avx2(const ParticleSet& p, double bin_xy, double bin_theta,
                                                          double* bx, double* by, double* bt) {
  constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
  const __m256d size_xy = _mm256_set1_pd(bin_xy), size_theta = _mm256_set1_pd(bin_theta), pi = _mm256_set1_pd(M_PI);
  std::size_t i = 0;
  for (; i + 4 <= p.size(); i += 4) {
    _mm256_storeu_pd(bx + i, _mm256_round_pd(_mm256_div_pd(_mm256_loadu_pd(&p.x[i]), size_xy), kFloor));
    _mm256_storeu_pd(by + i, _mm256_round_pd(_mm256_div_pd(_mm256_loadu_pd(&p.y[i]), size_xy), kFloor));
    _mm256_storeu_pd(bt + i, _mm256_round_pd(_mm256_div_pd(_mm256_add_pd(_mm256_loadu_pd(&p.theta[i]), pi), size_theta), kFloor));
  }
  bin_coordinates_portable(p, bin_xy, bin_theta, i, bx, by, bt);
}
#endif

void bin_coordinates(const ParticleSet& p, double bin_xy, double bin_theta, double* bx, double* by, double* bt) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (world::cpu_has_avx2()) return bin_coordinates_avx2(p, bin_xy, bin_theta, bx, by, bt);
#endif
  bin_coordinates_portable(p, bin_xy, bin_theta, 0, bx, by, bt);
}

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
  // Whether every bin's heading index is in [0, theta_bins): then adjacency
  // below is symmetric. (A heading below -pi gives a negative index, whose
  // neighbours wrap into [0, theta_bins) while theirs do not lead back.)
  bool symmetric = true;
  std::vector<double> bins(3 * p.size());
  double *bx = bins.data(), *by = bx + p.size(), *bt = by + p.size();
  bin_coordinates(p, bin_xy, bin_theta, bx, by, bt);
  for (std::size_t i = 0; i < p.size(); ++i) {
    long t = static_cast<long>(bt[i]);
    if (t < 0 || t >= theta_bins) t %= theta_bins;  // headings in [-pi, pi) need no division
    symmetric = symmetric && t >= 0;
    const BinKey k{static_cast<long>(bx[i]), static_cast<long>(by[i]), t};
    // A tracked set's neighbours in index order mostly share a bin.
    bin_of_particle[i] = i > 0 && k == keys[bin_of_particle[i - 1]] ? bin_of_particle[i - 1] : bin_of_key.insert(k, keys);
  }
  // Join each bin with its occupied neighbours (union-find). Symmetric
  // adjacency needs only the 13 offsets after (0, 0, 0) in lexicographic
  // order: they reach every adjacent pair from one of its two bins (the
  // other 13, and the bin itself, join nothing new), so the components are
  // the same, and the clusters below depend on nothing else.
  std::vector<std::size_t> parent(keys.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const long first_dx = symmetric ? 0 : -1;
  for (std::size_t b = 0; b < keys.size(); ++b)
    for (long dx = first_dx; dx <= 1; ++dx)
      for (long dy = symmetric && dx == 0 ? 0 : -1; dy <= 1; ++dy)
        for (long dt = symmetric && dx == 0 && dy == 0 ? 1 : -1; dt <= 1; ++dt) {
          const BinKey n{keys[b].x + dx, keys[b].y + dy, (keys[b].t + dt + theta_bins) % theta_bins};
          const std::size_t other = bin_of_key.find(n, keys);
          if (other == BinIndex::kEmpty) continue;
          const std::size_t ra = find_root(parent, b), rb = find_root(parent, other);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
  // Clusters in the order of their first particle, members in index order:
  // each particle's cluster and the clusters' sizes first, then the lists
  // filled in one go.
  std::vector<std::size_t> cluster_of_bin(keys.size(), BinIndex::kEmpty), cluster_of_root(keys.size(), BinIndex::kEmpty);
  std::vector<std::size_t> sizes;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t& cluster = cluster_of_bin[bin_of_particle[i]];
    if (cluster == BinIndex::kEmpty) {
      std::size_t& of_root = cluster_of_root[find_root(parent, bin_of_particle[i])];
      if (of_root == BinIndex::kEmpty) {
        of_root = sizes.size();
        sizes.push_back(0);
      }
      cluster = of_root;
    }
    bin_of_particle[i] = cluster;  // from here on, the particle's cluster
    ++sizes[cluster];
  }
  ClusterMembers members(sizes.size());
  if (sizes.size() == 1) {  // a tracked set, often: every particle
    members[0].resize(p.size());
    std::iota(members[0].begin(), members[0].end(), std::size_t{0});
    return members;
  }
  for (std::size_t c = 0; c < sizes.size(); ++c) members[c].reserve(sizes[c]);
  for (std::size_t i = 0; i < p.size(); ++i) members[bin_of_particle[i]].push_back(i);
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

std::optional<world::Pose2> compact_mean(const ParticleSet& set, std::size_t kept, double max_spread,
                                         const Headings* headings) {
  double max_lw = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kept; ++i) max_lw = std::max(max_lw, set.log_weight[i]);
  if (!std::isfinite(max_lw)) return std::nullopt;
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sc = 0.0, ss = 0.0;
  for_each_exp(
      kept, [&](std::size_t i) { return set.log_weight[i] - max_lw; },
      [&](std::size_t i, double w) {
        const double x = set.x[i], y = set.y[i];
        sw += w;
        sx += w * x;
        sy += w * y;
        sxx += w * x * x;
        syy += w * y * y;
        double s, c;
        heading_sincos(headings, set.theta, i, s, c);
        sc += w * c;
        ss += w * s;
      });
  const double mx = sx / sw, my = sy / sw;
  const double spread = std::sqrt(std::max(0.0, sxx / sw - mx * mx + syy / sw - my * my));
  if (spread >= max_spread) return std::nullopt;
  return world::Pose2(mx, my, std::atan2(ss, sc));
}

}  // namespace localization
