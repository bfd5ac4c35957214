#include "localization/sensor/robot_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "localization/belief.h"
#include "world/portable_math.h"

namespace localization {

double RobotDetectionModel::weigh(Belief& belief, const world::Pose2& motion, const RobotDetection& detection) {
  if (!detection.density) throw std::invalid_argument("RobotDetection without a density");
  const TeamDensity& density = *detection.density;
  const Belief::FloatHeadings& h = belief.float_headings();
  const ParticleSet& p = belief.particles();
  double sd, cd;
  world::portable_sincos(motion.theta, sd, cd);
  log_likelihoods_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double c = h.cos[i], s = h.sin[i];
    // particle ⊕ motion: the pose at the capture stamp.
    log_likelihoods_[i] = density.log_at(p.x[i] + c * motion.x - s * motion.y, p.y[i] + s * motion.x + c * motion.y,
                                         c * cd - s * sd, s * cd + c * sd);
  }
  const double log_marginal = belief.reweigh(log_likelihoods_);
  if (log_marginal == -std::numeric_limits<double>::infinity()) return 0.0;
  ++count_;
  return std::max(0.0, -std::expm1(density.log_outlier() - log_marginal));
}

}  // namespace localization
