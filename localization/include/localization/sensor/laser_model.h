#pragma once
// The laser's measurement model as the filter's update asks it: the
// log-likelihood of a scan for every pose of a set (the particles, the
// odometry check's hypothesis and scan-match candidates). Two
// implementations, chosen by MclConfig::laser_model: the likelihood field
// (likelihood_field_laser.h) and the beam model (beam_laser.h). One virtual
// call per set weighed; the loops over particles and beams are inside.

#include <cstddef>
#include <memory>
#include <variant>
#include <vector>

#include "localization/sensor/beam_model.h"
#include "localization/sensor/likelihood_field.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace localization {

struct MclConfig;
struct ParticleSet;
class ParticleSummary;
class ThreadPool;

// One scan as the model weighs by it.
struct LaserReading {
  std::size_t beams = 0;  // the beams each pose is weighed by (0: nothing to weigh)
  std::variant<FieldScan, BeamScan> scan;  // as the model that read it selected them
};

class LaserModel {
 public:
  virtual ~LaserModel() = default;

  // Selects the beams of `scan`.
  virtual LaserReading read(const world::LaserScan& scan) = 0;
  // out[i]: the log-likelihood of `set`'s pose i by `reading` and `field`
  // (the beam model has one). `summary`: the set's summary when `set` is
  // the filter's own particles (its headings serve the estimate after).
  virtual void log_likelihoods(const LaserReading& reading, Field field, const ParticleSet& set,
                               std::vector<double>& out, ParticleSummary* summary = nullptr) = 0;
  // Whether log_likelihood_pairs can be asked (a likelihood field with a tracking field).
  virtual bool has_tracking_field() const { return false; }
  // out by the default field and tracking by the tracking field, in one pass.
  virtual void log_likelihood_pairs(const LaserReading& reading, const ParticleSet& set, std::vector<double>& out,
                                    std::vector<double>& tracking, ParticleSummary* summary);
  // Wall seconds of one-time work inside the updates so far (the beam
  // model's ray table, built at the first scan).
  virtual double setup_seconds() const { return 0.0; }
};

// The model MclConfig::laser_model names, weighing on `pool` (or none).
std::unique_ptr<LaserModel> make_laser_model(const MclConfig& config, std::shared_ptr<const world::OccupancyGrid> map,
                                             ThreadPool* pool);

}  // namespace localization
