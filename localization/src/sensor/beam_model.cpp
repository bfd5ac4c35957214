#include "localization/sensor/beam_model.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <functional>
#include <thread>

#include "localization/particles.h"
#include "localization/sensor/laser_beams.h"
#include "localization/thread_pool.h"

namespace localization {

BeamModel::BeamModel(const BeamModelParams& params, std::shared_ptr<const world::OccupancyGrid> grid,
                     ThreadPool* pool)
    : params_(params), grid_(std::move(grid)), pool_(pool) {}

BeamModel::~BeamModel() = default;

double BeamModel::probability(double z, double expected) const {
  const BeamModelParams& p = params_;
  const double zmax = max_range_;
  const double e = z - expected;
  double pz = p.hit_weight * std::exp(-e * e / (2.0 * p.hit_stddev * p.hit_stddev)) /
              (p.hit_stddev * std::sqrt(2.0 * M_PI));
  if (z < expected) pz += p.short_weight * p.short_decay * std::exp(-p.short_decay * z);
  if (z >= zmax) pz += p.max_weight;
  if (z < zmax) pz += p.random_weight / zmax;
  return pz;
}

void BeamModel::build_tables(double max_range) {
  const auto start = std::chrono::steady_clock::now();
  max_range_ = max_range;
  // Table rows are cast on every core even when the filter runs on one
  // (each row is cast on its own, so the table is the same for any count).
  const int available = static_cast<int>(std::thread::hardware_concurrency());
  if (!cores_ && available > (pool_ ? pool_->threads() : 1)) cores_ = std::make_unique<ThreadPool>(std::min(available, 64));
  // Casts nothing yet: prepare() casts the rows the particles need.
  table_ = std::make_unique<RayTable>(*grid_, max_range, params_.table_angles,
                                      params_.table_max_megabytes * 1024.0 * 1024.0);
  quantum_ = std::max(0.01, max_range / 1000.0);
  bins_ = static_cast<int>(std::ceil(max_range / quantum_)) + 1;  // last bin: the maximum range itself
  log_p_.resize(static_cast<std::size_t>(bins_) * bins_);
  for (int m = 0; m < bins_; ++m) {
    const double z = m == bins_ - 1 ? max_range : m * quantum_;
    for (int x = 0; x < bins_; ++x)
      log_p_[static_cast<std::size_t>(m) * bins_ + x] = static_cast<float>(std::log(probability(z, std::min(x * quantum_, max_range))));
  }
  setup_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

BeamScan BeamModel::read(const world::LaserScan& scan) {
  // A longer-ranged laser (the Intel log's SICK reports up to 81.8 m) is
  // read as if it ended at the table's longest range.
  const double max_range = std::min(effective_max_range(scan, params_.max_range), RayTable::kLongestRange);
  if (max_range != max_range_) build_tables(max_range);
  BeamScan b;
  b.max_range = max_range;
  for (const LaserBeam& beam : select_beams(scan, params_.max_beams, max_range, true)) {
    b.ranges.push_back(beam.max_range ? bins_ - 1
                                      : std::min(bins_ - 2, static_cast<int>(std::lround(beam.range / quantum_))));
    b.angles.push_back(beam.angle);
  }
  b.sensor_x = scan.sensor_pose.x;
  b.sensor_y = scan.sensor_pose.y;
  return b;
}

std::int32_t BeamModel::table_row(const BeamScan& scan, double x, double y, double theta) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const double sx = scan.sensor_x, sy = scan.sensor_y;
  const world::CellIndex cell = grid_->cell_of({x + c * sx - s * sy, y + s * sx + c * sy});
  return grid_->in_bounds(cell.col, cell.row) ? table_->row_of(cell.col, cell.row) : -1;
}

void BeamModel::fill_rows(const std::vector<std::int32_t>& rows) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t before = table_->filled_rows();
  table_->fill(rows, cores_ ? cores_.get() : pool_);
  if (table_->filled_rows() != before)
    setup_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BeamModel::find_rows(const BeamScan& scan, const ParticleSet& p) {
  needed_rows_.resize(p.size());
  auto rows = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) needed_rows_[i] = table_row(scan, p.x[i], p.y[i], p.theta[i]);
  };
  if (pool_)
    pool_->parallel_for(p.size(), rows);
  else
    rows(0, p.size());
}

void BeamModel::prepare(const BeamScan& scan, const ParticleSet& p) {
  assert(scan.max_range == max_range_);
  if (table_->filled_rows() == table_->rows()) return;  // complete: nothing left to cast
  find_rows(scan, p);
  fill_rows(needed_rows_);
}

void BeamModel::log_likelihoods(const BeamScan& scan, const ParticleSet& p, double* out) {
  assert(scan.max_range == max_range_);
  std::function<void(std::size_t, std::size_t)> chunk;
  if (table_->filled_rows() == table_->rows()) {
    // Complete: one pass, each particle's row found as it is weighed.
    chunk = [&](std::size_t begin, std::size_t end) { log_likelihoods(scan, p, begin, end, out + begin); };
  } else {
    find_rows(scan, p);
    fill_rows(needed_rows_);
    chunk = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) out[i] = weigh_row(scan, needed_rows_[i], p.theta[i]);
    };
  }
  if (pool_)
    pool_->parallel_for(p.size(), chunk);
  else
    chunk(0, p.size());
}

void BeamModel::fill_table() {
  const auto start = std::chrono::steady_clock::now();
  table_->fill_all(cores_ ? cores_.get() : pool_);
  setup_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double BeamModel::expected_range(const BeamScan& scan, double x, double y, double theta, std::size_t beam) {
  assert(scan.max_range == max_range_);
  const std::int32_t row = table_row(scan, x, y, theta);
  if (row < 0) return 0.0;
  fill_rows({row});
  return table_->range(row, table_->angle_index(theta + scan.angles[beam]));
}

double BeamModel::log_likelihood(const BeamScan& scan, double x, double y, double theta) {
  assert(scan.max_range == max_range_);
  const std::int32_t row = table_row(scan, x, y, theta);
  fill_rows({row});
  return weigh_row(scan, row, theta);
}

double BeamModel::weigh_row(const BeamScan& scan, std::int32_t row, double theta) const {
  const std::vector<int>& ranges = scan.ranges;
  const std::vector<double>& angles_of = scan.angles;
  const std::size_t n = ranges.size();
  const float* log_p = log_p_.data();
  double sum = 0.0;
  if (row < 0) {
    // Inside an obstacle or off the free space: every expected range is 0.
    for (std::size_t b = 0; b < n; ++b) sum += log_p[static_cast<std::size_t>(ranges[b]) * bins_];
    return sum;
  }
  const std::uint16_t* expected_mm = table_->row_data(row);
  const int angles = table_->angles();
  const double per_radian = angles / (2.0 * M_PI);
  const double inverse_quantum_mm = 0.001 / quantum_;
  for (std::size_t b = 0; b < n; ++b) {
    long k = std::lround((theta + angles_of[b]) * per_radian) % angles;
    if (k < 0) k += angles;
    const int expected_bin = static_cast<int>(expected_mm[k] * inverse_quantum_mm + 0.5);
    sum += log_p[static_cast<std::size_t>(ranges[b]) * bins_ + expected_bin];
  }
  return sum;
}

void BeamModel::log_likelihoods(const BeamScan& scan, const ParticleSet& p, std::size_t begin, std::size_t end,
                                double* out) const {
  assert(scan.max_range == max_range_);
  for (std::size_t i = begin; i < end; ++i) out[i - begin] = weigh(scan, p.x[i], p.y[i], p.theta[i]);
}

}  // namespace localization
