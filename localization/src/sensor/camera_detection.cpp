#include "localization/sensor/camera_detection.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "localization/belief.h"

namespace localization {

double CameraDetectionModel::weigh(Belief& belief, const world::Pose2& motion, const CameraDetection& detection) {
  const Belief::FloatHeadings& h = belief.float_headings();
  const ParticleSet& p = belief.particles();
  const DetectionLikelihood& likelihood = detection.likelihood;
  // particle ⊕ motion's translation.
  const double dx = motion.x, dy = motion.y;
  log_likelihoods_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    log_likelihoods_[i] = likelihood.at(p.x[i] + h.cos[i] * dx - h.sin[i] * dy, p.y[i] + h.sin[i] * dx + h.cos[i] * dy);
  const double log_marginal = belief.reweigh(log_likelihoods_);
  if (log_marginal == -std::numeric_limits<double>::infinity()) return 0.0;
  ++count_;
  // p(detection | belief) is the marginal; its outlier part is eps * density.
  return std::max(0.0, -std::expm1(likelihood.log_outlier() - log_marginal));
}

}  // namespace localization
