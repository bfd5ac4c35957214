#include "localization/policies/resampler.h"

#include "localization/policies/resampling.h"

namespace localization {

void Resampler::resample(Belief& belief, double random_probability, world::Mt19937_64& rng,
                         const FreeSpace& space) const {
  const ParticleSet& p = belief.particles();
  if (selective_fraction_ && random_probability == 0.0 &&
      !needs_resampling(belief.summary().effective_sample_size(p), p.size(), *selective_fraction_)) {
    belief.resampled(std::nullopt, 0);
    return;
  }
  const double offset = world::uniform01(rng);
  const double rounding = world::uniform01(rng);
  const std::vector<double>& w = belief.summary().weights(p);  // the last scan's bookkeeping had them
  const SampleSize::Draw d = sample_size_.draw(p, w, offset, random_probability, rounding);
  ParticleSet next;
  next.resize(d.count);
  for (std::size_t k = 0; k < d.drawn.size(); ++k) {
    next.x[k] = p.x[d.drawn[k]];
    next.y[k] = p.y[d.drawn[k]];
    next.theta[k] = p.theta[d.drawn[k]];
  }
  for (std::size_t k = d.drawn.size(); k < d.count; ++k) space.uniform_pose(rng, next.x[k], next.y[k], next.theta[k]);
  next.set_uniform_weights();
  belief.resampled(std::move(next), d.count - d.drawn.size());
}

}  // namespace localization
