#include "localization/sensor/team_density.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "world/portable_math.h"

namespace localization {
namespace {

// (xx, xy, yy) of R(theta) S R(theta)^T from cos 2 theta and sin 2 theta.
Eigen::Vector3d turned(const Eigen::Matrix2d& s, double cos2, double sin2) {
  const double mean = 0.5 * (s(0, 0) + s(1, 1)), half = 0.5 * (s(0, 0) - s(1, 1)), b = s(0, 1);
  return {mean + half * cos2 - b * sin2, half * sin2 + b * cos2, mean - half * cos2 + b * sin2};
}

void check(const RelativeObservation& o, const TeamDensityParams& p, double outlier_density, std::size_t points) {
  if (points == 0) throw std::invalid_argument("TeamDensity: no particles");
  if (!o.position.allFinite()) throw std::invalid_argument("TeamDensity: observation not finite");
  const Eigen::Matrix2d& c = o.covariance;
  if (!c.allFinite() || std::abs(c(0, 1) - c(1, 0)) > 1e-12 * (1.0 + c.cwiseAbs().maxCoeff()) || c(0, 0) <= 0.0 ||
      c.determinant() <= 0.0)
    throw std::invalid_argument("TeamDensity: covariance not symmetric positive definite");
  if (!(p.outlier_weight >= 0.0 && p.outlier_weight < 1.0) || p.max_components == 0 || p.heading_bins < 1 ||
      !(outlier_density > 0.0 && std::isfinite(outlier_density)))
    throw std::invalid_argument("TeamDensity: parameters out of range");
}

// Each particle's pose moved by `motion`: position and heading's cos, sin.
struct Moved {
  std::vector<Eigen::Vector2d> position;
  std::vector<double> cos, sin, weight;
};

Moved moved(const ParticleSet& set, const world::Pose2& motion) {
  Moved m;
  double sd, cd;
  world::portable_sincos(motion.theta, sd, cd);
  const std::size_t n = set.size();
  std::vector<double> sin(n), cos(n);
  world::portable_sincos(set.theta.data(), n, sin.data(), cos.data());  // headings_of's bits, vectorised
  m.weight = set.weights();
  m.position.resize(n);
  m.cos.resize(n);
  m.sin.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = sin[i], c = cos[i];
    m.position[i] = {set.x[i] + c * motion.x - s * motion.y, set.y[i] + s * motion.x + c * motion.y};
    m.cos[i] = c * cd - s * sd;
    m.sin[i] = s * cd + c * sd;
  }
  return m;
}

}  // namespace

TeamDensity TeamDensity::of_detected(const ParticleSet& detector, const world::Pose2& detector_motion,
                                     const RelativeObservation& o, double outlier_density,
                                     const TeamDensityParams& params) {
  check(o, params, outlier_density, detector.size());
  const Moved m = moved(detector, detector_motion);
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector3d> covariances;
  for (std::size_t i = 0; i < m.position.size(); ++i) {
    const double c = m.cos[i], s = m.sin[i];
    points.emplace_back(m.position[i].x() + c * o.position.x() - s * o.position.y(),
                        m.position[i].y() + s * o.position.x() + c * o.position.y());
    covariances.push_back(turned(o.covariance, c * c - s * s, 2.0 * s * c));
  }
  TeamDensity d;
  d.build(points, m.weight, covariances, o, false, outlier_density, params);
  return d;
}

TeamDensity TeamDensity::of_detector(const ParticleSet& detected, const world::Pose2& detected_motion,
                                     const RelativeObservation& o, double outlier_density,
                                     const TeamDensityParams& params) {
  check(o, params, outlier_density, detected.size());
  const Moved m = moved(detected, detected_motion);
  TeamDensity d;
  d.build(m.position, m.weight, {}, o, true, outlier_density, params);
  return d;
}

void TeamDensity::build(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& weights,
                        const std::vector<Eigen::Vector3d>& covariances, const RelativeObservation& o,
                        bool detector_side, double outlier_density, const TeamDensityParams& params) {
  detector_side_ = detector_side;
  offset_ = o.position;
  heading_bins_ = detector_side ? params.heading_bins : 1;
  log_keep_ = std::log1p(-params.outlier_weight);
  log_outlier_ = params.outlier_weight > 0.0 ? std::log(params.outlier_weight * outlier_density)
                                             : -std::numeric_limits<double>::infinity();
  // A density tree (Fox et al.): the leaf with the most weighted spread is
  // split at its weighted median along its wider axis, until there are
  // max_components leaves or every leaf is narrower than half the
  // observation's smallest standard deviation (its Gaussian then hides the
  // rest of the leaf's shape).
  const double smallest_sd = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(o.covariance).eigenvalues()(0));
  const double fine_enough = 0.25 * smallest_sd * smallest_sd;  // (sd / 2)^2
  // Each leaf keeps its members in x order and in y order, so a split at
  // the weighted median along either axis is a cut of one list and a stable
  // partition of the other (linear, no sort after the first).
  struct Leaf {
    std::vector<std::size_t> by[2];
    double weight = 0.0;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    double priority() const { return weight * std::max(scatter(0, 0), scatter(1, 1)); }
  };
  const auto summarise = [&](Leaf& leaf) {
    leaf.weight = 0.0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const std::size_t i : leaf.by[0]) {
      leaf.weight += weights[i];
      sum += weights[i] * points[i];
    }
    leaf.mean = leaf.weight > 0.0 ? Eigen::Vector2d(sum / leaf.weight) : points[leaf.by[0].front()];
    leaf.scatter.setZero();
    for (const std::size_t i : leaf.by[0]) {
      const Eigen::Vector2d d = points[i] - leaf.mean;
      leaf.scatter += weights[i] * d * d.transpose();
    }
    if (leaf.weight > 0.0) leaf.scatter /= leaf.weight;
  };
  std::vector<Leaf> leaves(1);
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<std::pair<double, std::size_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) keyed[i] = {points[i](axis), i};
    std::sort(keyed.begin(), keyed.end());  // ties by index: the same order everywhere
    std::vector<std::size_t>& order = leaves[0].by[axis];
    order.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) order[i] = keyed[i].second;
  }
  summarise(leaves[0]);
  std::vector<char> upper_side(points.size(), 0);
  while (leaves.size() < params.max_components) {
    std::size_t widest = 0;
    for (std::size_t k = 1; k < leaves.size(); ++k)
      if (leaves[k].priority() > leaves[widest].priority()) widest = k;
    Leaf& leaf = leaves[widest];
    const int axis = leaf.scatter(0, 0) >= leaf.scatter(1, 1) ? 0 : 1;
    const std::vector<std::size_t>& along = leaf.by[axis];
    if (along.size() < 2 || leaf.scatter(axis, axis) <= fine_enough) break;
    // The weighted median; both halves keep at least one point.
    double below = 0.0;
    std::size_t cut = 1;
    for (; cut < along.size() - 1; ++cut) {
      below += weights[along[cut - 1]];
      if (below >= 0.5 * leaf.weight) break;
    }
    Leaf upper;
    for (std::size_t k = 0; k < along.size(); ++k) upper_side[along[k]] = k >= cut;
    for (int a = 0; a < 2; ++a) {
      std::vector<std::size_t> low;
      for (const std::size_t i : leaf.by[a]) (upper_side[i] ? upper.by[a] : low).push_back(i);
      leaf.by[a] = std::move(low);
    }
    summarise(leaf);
    summarise(upper);
    leaves.push_back(std::move(upper));
  }
  // Each leaf: its weight, mean and scatter, plus the observation's
  // covariance as its points' headings turn it (the detected side).
  std::vector<Eigen::Matrix2d> spread;
  for (const Leaf& leaf : leaves) {
    if (!(leaf.weight > 0.0)) continue;
    Eigen::Matrix2d s = leaf.scatter;
    if (!covariances.empty()) {
      Eigen::Vector3d cov = Eigen::Vector3d::Zero();
      for (const std::size_t i : leaf.by[0]) cov += weights[i] * covariances[i];
      cov /= leaf.weight;
      s(0, 0) += cov(0);
      s(0, 1) += cov(1);
      s(1, 0) += cov(1);
      s(1, 1) += cov(2);
    }
    means_.push_back(leaf.mean);
    weights_.push_back(leaf.weight);
    spread.push_back(s);
  }
  // Components in order of their means' x, so that a weighed pose reads only
  // those within reach (log_at).
  {
    std::vector<std::size_t> order(means_.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return means_[a].x() < means_[b].x() || (means_[a].x() == means_[b].x() && a < b);
    });
    std::vector<Eigen::Vector2d> m;
    std::vector<double> w;
    std::vector<Eigen::Matrix2d> c;
    for (const std::size_t k : order) {
      m.push_back(means_[k]);
      w.push_back(weights_[k]);
      c.push_back(spread[k]);
    }
    means_ = std::move(m);
    weights_ = std::move(w);
    spread = std::move(c);
  }
  double total = 0.0;
  for (const double w : weights_) total += w;
  for (double& w : weights_) w /= total;
  // The detector's side adds the observation's covariance turned by the
  // weighed pose's heading: one table per heading bin.
  const std::size_t n = means_.size();
  for (const Eigen::Vector2d& m : means_) {
    mean_x_.push_back(m.x());
    mean_y_.push_back(m.y());
  }
  const std::size_t cells = n * static_cast<std::size_t>(heading_bins_);
  log_norm_.resize(cells);
  info_xx_.resize(cells);
  info_xy_.resize(cells);
  info_yy_.resize(cells);
  for (int b = 0; b < heading_bins_; ++b) {
    Eigen::Matrix2d extra = Eigen::Matrix2d::Zero();
    if (detector_side_) {
      const double theta = -M_PI + (b + 0.5) * 2.0 * M_PI / heading_bins_;
      const Eigen::Vector3d t = turned(o.covariance, std::cos(2.0 * theta), std::sin(2.0 * theta));
      extra << t(0), t(1), t(1), t(2);
    }
    for (std::size_t k = 0; k < n; ++k) {
      // A floor of 1 mm^2 keeps a leaf of one point with no spread proper.
      const Eigen::Matrix2d c = spread[k] + extra + 1e-6 * Eigen::Matrix2d::Identity();
      const double det = c.determinant();
      const std::size_t at = static_cast<std::size_t>(b) * n + k;
      log_norm_[at] = std::log(weights_[k]) + log_keep_ - std::log(2.0 * M_PI) - 0.5 * std::log(det);
      // -0.5 times the inverse covariance, so the exponent is one dot product.
      info_xx_[at] = -0.5 * c(1, 1) / det;
      info_xy_[at] = c(0, 1) / det;  // -0.5 * 2 * (-c01 / det)
      info_yy_[at] = -0.5 * c(0, 0) / det;
      // Beyond kReachSigmas standard deviations in x the exponent is below
      // -kReachSigmas^2 / 2 whatever y is.
      reach_x_ = std::max(reach_x_, kReachSigmas * std::sqrt(c(0, 0)));
    }
  }
}

double TeamDensity::log_at(double x, double y, double cos_t, double sin_t) const {
  const std::size_t n = means_.size();
  std::size_t table = 0;
  if (detector_side_) {
    // Where the other robot would be from this pose.
    const double px = x + cos_t * offset_.x() - sin_t * offset_.y();
    const double py = y + sin_t * offset_.x() + cos_t * offset_.y();
    x = px, y = py;
    const double theta = std::atan2(sin_t, cos_t);
    int b = static_cast<int>(std::floor((theta + M_PI) / (2.0 * M_PI) * heading_bins_));
    b = std::min(std::max(b, 0), heading_bins_ - 1);
    table = static_cast<std::size_t>(b) * n;
  }
  // The components' exponents a chunk at a time, their exponentials in one
  // vectorised call (world::portable_exp: the same bits on every machine).
  // Only the components whose means are within reach in x: a component
  // further off adds under exp(-kReachSigmas^2 / 2) = 4e-11 of its peak.
  const auto first = std::lower_bound(mean_x_.begin(), mean_x_.end(), x - reach_x_);
  const auto last = std::upper_bound(first, mean_x_.end(), x + reach_x_);
  const std::size_t from = static_cast<std::size_t>(first - mean_x_.begin());
  const std::size_t to = static_cast<std::size_t>(last - mean_x_.begin());
  constexpr std::size_t kChunk = 64;
  double e[kChunk];
  double sum = 0.0;
  for (std::size_t begin = from; begin < to; begin += kChunk) {
    const std::size_t m = std::min(kChunk, to - begin);
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t k = begin + j, t = table + k;
      const double dx = x - mean_x_[k], dy = y - mean_y_[k];
      e[j] = log_norm_[t] + info_xx_[t] * dx * dx + info_xy_[t] * dx * dy + info_yy_[t] * dy * dy;
    }
    world::portable_exp(e, m, e);
    for (std::size_t j = 0; j < m; ++j) sum += e[j];
  }
  if (!(sum > 0.0)) return log_outlier_;
  const double log_mixture = std::log(sum);
  if (log_outlier_ == -std::numeric_limits<double>::infinity()) return log_mixture;
  const double hi = std::max(log_mixture, log_outlier_), lo = std::min(log_mixture, log_outlier_);
  return hi + std::log1p(std::exp(lo - hi));
}

Eigen::Vector2d TeamDensity::mean() const {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < means_.size(); ++k) m += weights_[k] * means_[k];
  return m;
}

}  // namespace localization
