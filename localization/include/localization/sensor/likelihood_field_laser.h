#pragma once
// The likelihood field (likelihood_field.h) as the filter's laser model:
// the particles weighed in chunks on the filter's pool.

#include "localization/sensor/laser_model.h"
#include "localization/sensor/likelihood_field.h"

namespace localization {

class LikelihoodFieldLaser final : public LaserModel {
 public:
  LikelihoodFieldLaser(const LikelihoodFieldParams& params, const world::OccupancyGrid& map, ThreadPool* pool)
      : field_(params, map), pool_(pool) {}

  LaserReading read(const world::LaserScan& scan) override;
  void log_likelihoods(const LaserReading& reading, Field field, const ParticleSet& set, std::vector<double>& out,
                       ParticleSummary* summary) override;
  bool has_tracking_field() const override { return field_.has_tracking_field(); }
  void log_likelihood_pairs(const LaserReading& reading, const ParticleSet& set, std::vector<double>& out,
                            std::vector<double>& tracking, ParticleSummary* summary) override;

 private:
  LikelihoodFieldModel field_;
  ThreadPool* pool_;
};

}  // namespace localization
