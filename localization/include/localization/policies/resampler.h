#pragma once
// The resampling policy: low-variance resampling (resampling.h) of as many
// samples as the sample-size policy asks, the uniform ones augmented MCL
// asks for at the end; with selective resampling (Doucet) only when the
// effective sample size has fallen below a fraction of the count.

#include <optional>

#include "localization/belief.h"
#include "localization/free_space.h"
#include "localization/policies/sample_size.h"
#include "world/random.h"

namespace localization {

class Resampler {
 public:
  // `fraction` in (0, 1]: MclConfig::selective_resampling_fraction, or
  // nothing to resample at every update.
  Resampler(std::optional<double> selective_fraction, SampleSize sample_size)
      : selective_fraction_(selective_fraction), sample_size_(sample_size) {}

  // Resamples `belief` (draws from `rng`: the offset, the rounding of the
  // uniform count, then the uniform poses), `random_probability` of the
  // samples uniform over `space`.
  void resample(Belief& belief, double random_probability, world::Mt19937_64& rng, const FreeSpace& space) const;

 private:
  std::optional<double> selective_fraction_;
  SampleSize sample_size_;
};

}  // namespace localization
