#include "localization/policies/tracking_field.h"

#include <cmath>

#include "localization/belief.h"

namespace localization {

namespace {
// The moving average's rate per update (as the odometry check's recent level).
constexpr double kRate = 0.1;
}  // namespace

FieldChoice TrackingFieldChoice::choose(LaserModel& laser, const LaserReading& reading, const Belief& belief,
                                        bool compact, std::vector<double>& values, std::vector<double>& other) {
  const ParticleSet& p = belief.particles();
  const std::size_t n = p.size();
  laser.log_likelihood_pairs(reading, p, values, other, &belief.summary());
  // A precise track: one compact hypothesis of the tracked samples whose
  // tracking-field weights, on average over the recent updates that could
  // use it, keep tracking_min_ess_fraction of them effective. A likelihood
  // narrower than the motion spreads the samples leaves a handful carrying
  // all the weight (Intel log: 0.1-2% of them, against 10-36% on the UoB
  // bag and 5-24% in the simulated office).
  FieldChoice c;
  std::optional<JointSums> sums;
  if (compact && belief.injected() == 0) {
    // tempered_effective_sample_size(log_weight, tracking, 1.0), its sums kept.
    JointSums t;
    t.joint.resize(n);
    for (std::size_t i = 0; i < n; ++i) t.joint[i] = p.log_weight[i] + other[i];
    t.log_total = log_sum_exp(t.joint);
    t.ess = effective_sample_size_of(t.joint, t.log_total);
    const double ess = t.ess / static_cast<double>(n);
    ess_average_ = ess_average_ ? *ess_average_ + kRate * (ess - *ess_average_) : ess;
    sums = std::move(t);
  }
  c.precise_track = compact && ess_average_ && *ess_average_ >= min_ess_fraction_;
  // It weighs only when no uniform samples were just injected: a recovery
  // weighs them by the default field, which reaches a sample 0.2-0.3 m off
  // (office_kidnap seeds 1-8, the tracking field weighing during recovery
  // too: recovered 16.2-34.1 s after the kidnapping, against 11.1-19.8 s;
  // localization/README.md).
  const bool use = c.precise_track && belief.injected() == 0;
  if (use != on_tracking_) {
    std::vector<double> by_default(n), by_tracking(n);
    for (std::size_t i = 0; i < n; ++i) {
      by_default[i] = p.log_weight[i] + values[i];
      by_tracking[i] = p.log_weight[i] + other[i];
    }
    const double shift = (log_sum_exp(by_tracking) - log_sum_exp(by_default)) / static_cast<double>(reading.beams);
    if (std::isfinite(shift)) c.scale_shift = use ? shift : -shift;
    on_tracking_ = use;
  }
  if (use) {
    c.field = Field::kTracking;
    c.tracking_sums = std::move(sums);
    values.swap(other);  // `other` holds the default field's now
    ++updates_;
  }
  return c;
}

}  // namespace localization
