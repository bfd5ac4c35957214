#include "localization/sensor/pose_likelihood.h"

#include "localization/belief.h"

namespace localization {

double PoseLikelihoodModel::weigh(Belief& belief, const world::Pose2& motion, const PoseLogLikelihood& m) {
  const ParticleSet& p = belief.particles();
  log_likelihoods_.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) log_likelihoods_[i] = m.log_likelihood(p.pose(i).compose(motion));
  return belief.reweigh(log_likelihoods_);
}

}  // namespace localization
