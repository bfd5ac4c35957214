#include "localization/particle_summary.h"

#include <emmintrin.h>  // SSE2: every x86-64

#include <cmath>
#include <cstring>

namespace localization {

namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

void ParticleSummary::follow(const ParticleSet& p) {
  const bool same_poses = same_bits(p.x, of_.x) && same_bits(p.y, of_.y) && same_bits(p.theta, of_.theta);
  if (same_poses && same_bits(p.log_weight, of_.log_weight)) return;
  of_ = p;
  estimate_.reset();
  weight_.reset();
  ess_.reset();
  if (!same_poses) {
    members_.reset();
    headings_.reset();
    pose_trig_.reset();
  }
}

const ClusterMembers& ParticleSummary::members(const ParticleSet& p, double bin_xy, double bin_theta) {
  follow(p);
  if (!members_ || bin_xy != members_->bin_xy || bin_theta != members_->bin_theta) {
    MembersOf m;
    m.bin_xy = bin_xy;
    m.bin_theta = bin_theta;
    m.members = cluster_members(p, bin_xy, bin_theta);
    members_ = std::move(m);
  }
  return members_->members;
}

const std::vector<double>& ParticleSummary::weights(const ParticleSet& p) {
  follow(p);
  return kept_weights();
}

const Headings& ParticleSummary::headings(const ParticleSet& p) {
  follow(p);
  return kept_headings();
}

const std::vector<double>& ParticleSummary::kept_weights() {
  if (!weight_) weight_ = of_.weights();
  return *weight_;
}

const Headings& ParticleSummary::kept_headings() {
  if (!headings_) headings_ = headings_of(of_);
  return *headings_;
}

const Estimate& ParticleSummary::estimate(const ParticleSet& p, double bin_xy, double bin_theta) {
  follow(p);
  if (!estimate_ || bin_xy != estimate_->bin_xy || bin_theta != estimate_->bin_theta) {
    const ClusterMembers& m = members(p, bin_xy, bin_theta);
    EstimateOf e;
    e.bin_xy = bin_xy;
    e.bin_theta = bin_theta;
    e.estimate = estimate_from_clusters(p, m, &kept_headings(), &kept_weights());
    estimate_ = std::move(e);
  }
  return estimate_->estimate;
}

double ParticleSummary::effective_sample_size(const ParticleSet& p) {
  follow(p);
  if (!ess_) ess_ = p.effective_sample_size();
  return *ess_;
}

double ParticleSummary::mean_sample_distance(const ParticleSet& p, const world::Pose2& motion,
                                             const Eigen::Vector2d& reference) {
  follow(p);
  const std::size_t n = p.size();
  const std::vector<double>& weight = kept_weights();
  if (!pose_trig_) {
    const Headings& h = kept_headings();
    PoseTrig t;
    t.cos.resize(n);
    t.sin.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double theta = world::normalize_angle(p.theta[i]);  // as p.pose(i) holds it
      if (std::memcmp(&theta, &p.theta[i], sizeof theta) == 0) {
        // Already normalised (the filter keeps them so): the headings' values.
        t.cos[i] = h.cos[i];
        t.sin[i] = h.sin[i];
      } else {
        world::portable_sincos(theta, t.sin[i], t.cos[i]);
      }
    }
    pose_trig_ = std::move(t);
  }
  // Pose2::transform_point and Eigen's norm written out, term for term,
  // two particles per SSE2 step (each lane the same IEEE operations, the
  // roots correctly rounded), and the sum in order, one add after the
  // other: it overlaps the next pair's roots, where a loop of its own
  // waited on all of them.
  const double tx = motion.x, ty = motion.y, rx = reference.x(), ry = reference.y();
  const double *x = p.x.data(), *y = p.y.data(), *c = pose_trig_->cos.data(), *s = pose_trig_->sin.data(),
               *w = weight.data();
  double sum = 0.0;
  std::size_t i = 0;
  const __m128d vtx = _mm_set1_pd(tx), vty = _mm_set1_pd(ty), vrx = _mm_set1_pd(rx), vry = _mm_set1_pd(ry);
  for (; i + 2 <= n; i += 2) {
    const __m128d ci = _mm_loadu_pd(c + i), si = _mm_loadu_pd(s + i);
    const __m128d dx = _mm_sub_pd(_mm_sub_pd(_mm_add_pd(_mm_loadu_pd(x + i), _mm_mul_pd(ci, vtx)), _mm_mul_pd(si, vty)), vrx);
    const __m128d dy = _mm_sub_pd(_mm_add_pd(_mm_add_pd(_mm_loadu_pd(y + i), _mm_mul_pd(si, vtx)), _mm_mul_pd(ci, vty)), vry);
    const __m128d weighted = _mm_mul_pd(_mm_loadu_pd(w + i), _mm_sqrt_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy))));
    sum += _mm_cvtsd_f64(weighted);
    sum += _mm_cvtsd_f64(_mm_unpackhi_pd(weighted, weighted));
  }
  for (; i < n; ++i) {
    const double dx = (x[i] + c[i] * tx - s[i] * ty) - rx;
    const double dy = (y[i] + s[i] * tx + c[i] * ty) - ry;
    sum += w[i] * std::sqrt(dx * dx + dy * dy);
  }
  return sum;
}

}  // namespace localization
