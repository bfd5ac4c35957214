#pragma once
// The sample-size policy: how many samples a resampling draws. With
// KLD-sampling (Fox 2003; Probabilistic Robotics 8.3.7, Table 8.4; kld.h)
// the count grows from min_particles until it covers the KL bound of the
// bins its own draw occupies, up to max_particles; without, the count stays.

#include <cstddef>
#include <vector>

#include "localization/config.h"
#include "localization/particles.h"

namespace localization {

class SampleSize {
 public:
  SampleSize(const KldParams& kld, std::size_t min_particles, std::size_t max_particles)
      : kld_(kld), min_(min_particles), max_(max_particles) {}

  // A draw: `drawn` (indices into the set, by low-variance resampling from
  // the weights) and `count`, the samples drawn plus the uniform ones.
  struct Draw {
    std::vector<std::size_t> drawn;
    std::size_t count = 0;
  };
  // `weights`: the set's linear weights; `offset` the low-variance start;
  // each count n holds min(n, floor(random_probability * n + rounding))
  // uniform samples (each counts as a bin of its own for KLD).
  Draw draw(const ParticleSet& set, const std::vector<double>& weights, double offset, double random_probability,
            double rounding) const;

 private:
  KldParams kld_;
  std::size_t min_, max_;
};

}  // namespace localization
