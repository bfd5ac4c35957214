#pragma once
// A measurement model given as a function: any log-likelihood of the
// robot's pose (a test's, or a sensor without a model of its own yet).

#include <functional>
#include <optional>
#include <vector>

#include "world/pose2.h"

namespace localization {

class Belief;

// The measurement: the function and the stamp it is of (nothing: now).
struct PoseLogLikelihood {
  std::optional<double> stamp;  // seconds
  const std::function<double(const world::Pose2&)>& log_likelihood;
};

class PoseLikelihoodModel {
 public:
  using Measurement = PoseLogLikelihood;
  // Multiplies every weight by exp(log_likelihood(pose)), pose: the particle
  // composed with `motion`; returns the log marginal (-inf: a collapse,
  // Belief::reweigh).
  double weigh(Belief& belief, const world::Pose2& motion, const PoseLogLikelihood& m);

 private:
  std::vector<double> log_likelihoods_;  // scratch, one per particle
};

}  // namespace localization
