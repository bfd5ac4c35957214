#include "localization/sensor/camera_non_detection.h"

#include <cmath>

#include "localization/belief.h"

namespace localization {

std::size_t CameraNonDetectionModel::weigh(Belief& belief, const world::Pose2& motion, const CameraNonDetection& frames) {
  const std::vector<const world::VisibilityRaster*>& rasters = frames.rasters;
  const Belief::FloatHeadings& headings = belief.float_headings();
  const Belief::WeightsInStep in_step = belief.weights_in_step();
  const ParticleSet& p = belief.particles();
  const double dx = motion.x, dy = motion.y;
  double* lw = in_step.log_weight;
  double* w = in_step.weight;
  double total = 0.0;
  const double* px = p.x.data();
  const double* py = p.y.data();
  const float* c = headings.cos.data();
  const float* s = headings.sin.data();
  const std::size_t n = p.size();
  if (rasters.size() == 1) {
    const world::VisibilityRaster::Lookup view = rasters.front()->lookup();
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint8_t code = view.code_at(px[i] + c[i] * dx - s[i] * dy, py[i] + s[i] * dx + c[i] * dy);
      lw[i] += view.log_factors[code];
      w[i] *= view.factors[code];
      total += w[i];
    }
  } else {
    std::vector<world::VisibilityRaster::Lookup> views;
    for (const world::VisibilityRaster* r : rasters) views.push_back(r->lookup());
    for (std::size_t i = 0; i < n; ++i) {
      const double x = px[i] + c[i] * dx - s[i] * dy, y = py[i] + s[i] * dx + c[i] * dy;
      double factor = 1.0, log_factor = 0.0;
      for (const world::VisibilityRaster::Lookup& view : views) {
        const std::uint8_t code = view.code_at(x, y);
        factor *= view.factors[code];
        log_factor += view.log_factors[code];
      }
      lw[i] += log_factor;
      w[i] *= factor;
      total += w[i];
    }
  }
  const double log_total = std::log(total), inverse_total = 1.0 / total;
  for (std::size_t i = 0; i < n; ++i) {
    lw[i] -= log_total;
    w[i] *= inverse_total;
  }
  count_ += rasters.size();
  return rasters.size();
}

}  // namespace localization
