#include "localization/particle_summary.h"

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
  have_estimate_ = have_weights_ = have_ess_ = false;
  if (!same_poses) have_members_ = have_headings_ = have_pose_trig_ = false;
}

const ClusterMembers& ParticleSummary::members(const ParticleSet& p, double bin_xy, double bin_theta) {
  follow(p);
  if (!have_members_ || bin_xy != members_bin_xy_ || bin_theta != members_bin_theta_) {
    members_ = cluster_members(p, bin_xy, bin_theta);
    members_bin_xy_ = bin_xy;
    members_bin_theta_ = bin_theta;
    have_members_ = true;
  }
  return members_;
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
  if (!have_weights_) {
    weight_ = of_.weights();
    have_weights_ = true;
  }
  return weight_;
}

const Headings& ParticleSummary::kept_headings() {
  if (!have_headings_) {
    headings_ = headings_of(of_);
    have_headings_ = true;
  }
  return headings_;
}

const Estimate& ParticleSummary::estimate(const ParticleSet& p, double bin_xy, double bin_theta) {
  follow(p);
  if (!have_estimate_ || bin_xy != bin_xy_ || bin_theta != bin_theta_) {
    const ClusterMembers& m = members(p, bin_xy, bin_theta);
    estimate_ = estimate_from_clusters(p, m, &kept_headings(), &kept_weights());
    bin_xy_ = bin_xy;
    bin_theta_ = bin_theta;
    have_estimate_ = true;
  }
  return estimate_;
}

double ParticleSummary::effective_sample_size(const ParticleSet& p) {
  follow(p);
  if (!have_ess_) {
    ess_ = p.effective_sample_size();
    have_ess_ = true;
  }
  return ess_;
}

double ParticleSummary::mean_sample_distance(const ParticleSet& p, const world::Pose2& motion,
                                             const Eigen::Vector2d& reference) {
  follow(p);
  const std::size_t n = p.size();
  kept_weights();
  if (!have_pose_trig_) {
    const Headings& h = kept_headings();
    cos_.resize(n);
    sin_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double theta = world::normalize_angle(p.theta[i]);  // as p.pose(i) holds it
      if (std::memcmp(&theta, &p.theta[i], sizeof theta) == 0) {
        // Already normalised (the filter keeps them so): the headings' values.
        cos_[i] = h.cos[i];
        sin_[i] = h.sin[i];
      } else {
        world::portable_sincos(theta, sin_[i], cos_[i]);
      }
    }
    have_pose_trig_ = true;
  }
  // Pose2::transform_point and Eigen's norm written out, term for term;
  // the distances in a loop of their own, which vectorizes (this file is
  // built without errno for sqrt, see CMakeLists.txt: the same correctly
  // rounded square roots), and the sum in order.
  const double tx = motion.x, ty = motion.y, rx = reference.x(), ry = reference.y();
  distance_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = (p.x[i] + cos_[i] * tx - sin_[i] * ty) - rx;
    const double dy = (p.y[i] + sin_[i] * tx + cos_[i] * ty) - ry;
    distance_[i] = std::sqrt(dx * dx + dy * dy);
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += weight_[i] * distance_[i];
  return sum;
}

}  // namespace localization
