#include "localization/policies/sensor_resetting.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "localization/belief.h"

namespace localization {

void SensorResetting::reset(Belief& belief, world::Mt19937_64& rng, const world::OccupancyGrid& map,
                            const DetectionObservation& detection, double share, const world::Pose2& offset) {
  const std::size_t n = belief.size();
  if (n < 2) return;  // nothing to keep beside the draws
  ParticleSet& particles = belief.redistribute();
  const std::size_t count = std::min(n - 1, std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(share * n))));
  // The lightest particles (ties by index, so the choice is reproducible).
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  const auto lighter = [&particles](std::size_t a, std::size_t b) {
    const double wa = particles.log_weight[a], wb = particles.log_weight[b];
    return wa < wb || (wa == wb && a < b);
  };
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count), order.end(), lighter);
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count));
  // The weight that stays with the others, renormalised to 1 - share.
  std::vector<bool> replaced(n, false);
  for (std::size_t k = 0; k < count; ++k) replaced[order[k]] = true;
  std::vector<double> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (!replaced[i]) kept.push_back(particles.log_weight[i]);
  const double log_kept = log_sum_exp(kept);
  const double keep_shift = std::log1p(-share) - log_kept;
  const double log_drawn = std::log(share / static_cast<double>(count));
  const Eigen::LLT<Eigen::Matrix2d> llt(detection.covariance);
  const Eigen::Matrix2d l = llt.matrixL();
  const world::Pose2 back = offset.inverse();  // from the capture stamp to the particles' frame
  for (std::size_t i = 0; i < n; ++i) {
    if (!replaced[i]) {
      // A belief with no weight left (kept all -inf) hands everything to the draws.
      particles.log_weight[i] =
          std::isfinite(log_kept) ? particles.log_weight[i] + keep_shift : -std::numeric_limits<double>::infinity();
      continue;
    }
    Eigen::Vector2d p = detection.position;
    // On free space: a robot is never inside a wall (a few tries, then the mean).
    for (int attempt = 0; attempt < 16; ++attempt) {
      const double n0 = world::standard_normal(rng), n1 = world::standard_normal(rng);
      const Eigen::Vector2d q = detection.position + l * Eigen::Vector2d(n0, n1);
      if (map.is_free(q)) {
        p = q;
        break;
      }
    }
    const double theta = world::normalize_angle(-M_PI + 2.0 * M_PI * world::uniform01(rng));
    const world::Pose2 now = world::Pose2{p.x(), p.y(), theta}.compose(back);
    particles.x[i] = now.x;
    particles.y[i] = now.y;
    particles.theta[i] = world::normalize_angle(now.theta);
    particles.log_weight[i] = std::isfinite(log_kept) ? log_drawn : -std::log(static_cast<double>(count));
  }
  ++count_;
}

}  // namespace localization
