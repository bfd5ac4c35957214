#pragma once
// The beam model (beam_model.h) as the filter's laser model.

#include <memory>

#include "localization/sensor/beam_model.h"
#include "localization/sensor/laser_model.h"

namespace localization {

class BeamLaser final : public LaserModel {
 public:
  BeamLaser(const BeamModelParams& params, std::shared_ptr<const world::OccupancyGrid> map, ThreadPool* pool)
      : beam_(params, std::move(map), pool) {}

  LaserReading read(const world::LaserScan& scan) override;
  // `field` and `summary` are unread: one mixture, no headings.
  void log_likelihoods(const LaserReading& reading, Field field, const ParticleSet& set, std::vector<double>& out,
                       ParticleSummary* summary) override;
  double setup_seconds() const override { return beam_.setup_seconds(); }

 private:
  BeamModel beam_;
};

}  // namespace localization
