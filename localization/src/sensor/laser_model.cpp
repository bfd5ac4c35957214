#include "localization/sensor/laser_model.h"

#include <cassert>
#include <functional>

#include "localization/config.h"
#include "localization/particle_summary.h"
#include "localization/sensor/beam_laser.h"
#include "localization/sensor/likelihood_field_laser.h"
#include "localization/thread_pool.h"

namespace localization {
namespace {

// A model's read scan with its beam count, as the filter keeps it.
template <class Scan>
LaserReading reading_of(Scan scan) {
  LaserReading r;
  r.beams = scan.beam_count();
  r.scan = std::move(scan);
  return r;
}

}  // namespace

void LaserModel::log_likelihood_pairs(const LaserReading&, const ParticleSet&, std::vector<double>&,
                                      std::vector<double>&, ParticleSummary*) {
  assert(false && "log_likelihood_pairs without a tracking field");
}

std::unique_ptr<LaserModel> make_laser_model(const MclConfig& config, std::shared_ptr<const world::OccupancyGrid> map,
                                             ThreadPool* pool) {
  if (config.laser_model == "beam") return std::make_unique<BeamLaser>(config.beam, std::move(map), pool);
  return std::make_unique<LikelihoodFieldLaser>(config.likelihood_field, *map, pool);
}

LaserReading LikelihoodFieldLaser::read(const world::LaserScan& scan) { return reading_of(field_.read(scan)); }

void LikelihoodFieldLaser::log_likelihoods(const LaserReading& reading, Field field, const ParticleSet& set,
                                           std::vector<double>& out_values, ParticleSummary* summary) {
  out_values.resize(set.size());
  double* out = out_values.data();
  const Headings* headings = summary ? &summary->headings(set) : nullptr;
  std::function<void(std::size_t, std::size_t)> chunk = [&](std::size_t b, std::size_t e) {
    field_.log_likelihoods(std::get<FieldScan>(reading.scan), field, set, b, e, out + b, headings);
  };
  if (pool_)
    pool_->parallel_for(set.size(), chunk);
  else
    chunk(0, set.size());
}

void LikelihoodFieldLaser::log_likelihood_pairs(const LaserReading& reading, const ParticleSet& set,
                                                std::vector<double>& out_values, std::vector<double>& tracking_values,
                                                ParticleSummary* summary) {
  const std::size_t n = set.size();
  out_values.resize(n);
  tracking_values.resize(n);
  double* out = out_values.data();
  double* tracking = tracking_values.data();
  const Headings* headings = summary ? &summary->headings(set) : nullptr;
  const auto chunk = [&](std::size_t b, std::size_t e) {
    field_.log_likelihood_pairs(std::get<FieldScan>(reading.scan), set, b, e, out + b, tracking + b, headings);
  };
  if (pool_)
    pool_->parallel_for(n, chunk);
  else
    chunk(0, n);
}

LaserReading BeamLaser::read(const world::LaserScan& scan) { return reading_of(beam_.read(scan)); }

void BeamLaser::log_likelihoods(const LaserReading& reading, Field, const ParticleSet& set, std::vector<double>& out,
                                ParticleSummary*) {
  out.resize(set.size());
  beam_.log_likelihoods(std::get<BeamScan>(reading.scan), set, out.data());  // casts the ray-table rows the particles need first, on the pool
}

}  // namespace localization
