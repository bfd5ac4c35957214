#pragma once
// Which of the likelihood field's two fields weighs a scan
// (LikelihoodFieldParams::tracking_hit_stddev): the sharper tracking field on
// a precise track, the default one for finding the robot, recovery and
// augmented MCL's averages (localization/README.md "One field to find the
// robot, a sharper one to track it").

#include <cstddef>
#include <optional>
#include <vector>

#include "localization/sensor/laser_model.h"

namespace localization {

class Belief;

// A joint (old log-weights plus a scan's log-likelihoods), its log_sum_exp
// and its effective sample size.
struct JointSums {
  std::vector<double> joint;
  double log_total = 0.0;
  double ess = 0.0;
};

// What the choice found for one scan.
struct FieldChoice {
  Field field = Field::kDefault;  // the field that weighs
  // A precise track: one compact hypothesis whose tracking-field weights keep
  // enough samples effective (the occlusion rule applies then).
  bool precise_track = false;
  // The tracking field's sums when it weighs (the update's own sums then).
  std::optional<JointSums> tracking_sums;
  // When the weighing field changed: what carries a per-beam log marginal
  // of the old field to the new one's scale (the two marginals of this
  // scan under the same weights, per beam); nothing when not finite.
  std::optional<double> scale_shift;
};

class TrackingFieldChoice {
 public:
  // `min_ess_fraction`: LikelihoodFieldParams::tracking_min_ess_fraction.
  explicit TrackingFieldChoice(double min_ess_fraction) : min_ess_fraction_(min_ess_fraction) {}

  // Weighs the belief's particles by both fields in one pass: `values` by
  // the field that weighs, `other` by the other one. `compact`: the tracked
  // samples form one compact hypothesis (the tracked mean exists).
  FieldChoice choose(LaserModel& laser, const LaserReading& reading, const Belief& belief, bool compact,
                     std::vector<double>& values, std::vector<double>& other);
  // New particles: the average starts again.
  void restart() { ess_average_.reset(); }

  // Updates weighed by the tracking field; whether the last choice was it.
  std::size_t update_count() const { return updates_; }
  bool last_chose_tracking() const { return on_tracking_; }

 private:
  double min_ess_fraction_;
  // The moving average (rate 0.1 per update) of the tracking field's
  // effective sample size fraction over the updates that could use it.
  std::optional<double> ess_average_;
  bool on_tracking_ = false;  // the last choice
  std::size_t updates_ = 0;
};

}  // namespace localization
