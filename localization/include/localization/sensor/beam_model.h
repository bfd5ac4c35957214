#pragma once
// The beam model of the paper's Fig. 1 (Probabilistic Robotics 6.3, Table
// 6.1): per beam a mixture of a Gaussian around the expected range, an
// exponential for short readings (unmodelled obstacles), a point mass at the
// maximum range and a uniform part; the product over beams, in log space.
// Expected ranges come from a RayTable; log p(z | z*) from a table quantised
// in steps of max(1 cm, max_range / 1000). The RayTable is filled lazily:
// the rows a particle set needs are cast before it is weighed
// (log_likelihoods of the whole set, or prepare), so the weights are the
// same bit for bit as with a full table, for any thread count and order.
// The tables are of one maximum range, the last scan read's: a scan read
// before one of another range must be read again (asserted).

#include <cstdint>
#include <memory>
#include <vector>

#include "localization/sensor/ray_table.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace localization {

struct ParticleSet;
class ThreadPool;

struct BeamModelParams {
  double hit_weight = 0.85;     // z_hit, Gaussian around the expected range
  double short_weight = 0.05;   // z_short, exponential for readings shorter than expected
  double max_weight = 0.05;     // z_max, point mass at the maximum range
  double random_weight = 0.05;  // z_rand, uniform over [0, max_range)
  double hit_stddev = 0.2;      // sigma_hit, metres
  double short_decay = 0.1;     // lambda_short, 1/metres
  int max_beams = 60;           // beams used per scan, evenly spaced (0: all)
  double max_range = 0.0;       // metres; 0 uses the scan's range_max
  int table_angles = 360;       // directions of the expected-range table (lowered to fit the budget)
  double table_max_megabytes = 200.0;  // memory budget of the expected-range table, MiB (2^20 bytes)
};

// One scan as the model weighs by it: the selected beams' measured-range
// bins and directions (robot frame), the sensor's offset in the robot frame,
// and the maximum range the bins are of.
struct BeamScan {
  std::vector<int> ranges;
  std::vector<double> angles;
  double sensor_x = 0.0, sensor_y = 0.0;
  double max_range = 0.0;
  std::size_t beam_count() const { return ranges.size(); }
};

class BeamModel {
 public:
  BeamModel(const BeamModelParams& params, std::shared_ptr<const world::OccupancyGrid> grid, ThreadPool* pool);
  ~BeamModel();

  // Selects the beams of `scan`; (re)builds the tables when its maximum
  // range is not the last scan's.
  BeamScan read(const world::LaserScan& scan);

  // The log likelihood of every particle into out[0, size), on the pool
  // (what BeamLaser calls): a pre-pass finds each particle's table row and
  // casts the rows not cast yet (on every core), then the weighing reads
  // the table and the rows found.
  void log_likelihoods(const BeamScan& scan, const ParticleSet& particles, double* out);
  // The pre-pass alone, for callers of the ranged log_likelihoods.
  void prepare(const BeamScan& scan, const ParticleSet& particles);
  // Casts every row of the ray table now (the up-front table of before).
  void fill_table();
  // Reads only: every particle in [begin, end) must have been prepare()d.
  // Safe to call from several threads at once.
  void log_likelihoods(const BeamScan& scan, const ParticleSet& particles, std::size_t begin, std::size_t end,
                       double* out) const;
  // One pose, its table row cast first when needed.
  double log_likelihood(const BeamScan& scan, double x, double y, double theta);

  // The mixture's p(z | z*) at full precision (no quantisation), for tests.
  double probability(double measured, double expected) const;
  // Expected range of the scan's selected beam `beam` for a robot at (x, y,
  // theta), its table row cast first when needed.
  double expected_range(const BeamScan& scan, double x, double y, double theta, std::size_t beam);
  const RayTable* table() const { return table_.get(); }
  // Wall seconds spent building the tables: setting them up (the first
  // read, and again when the maximum range changes) and casting the
  // ray table's rows as particles first need them.
  double setup_seconds() const { return setup_seconds_; }

 private:
  void build_tables(double max_range);
  // Table row of the cell holding the sensor of a robot at (x, y, theta); -1 when not free or off the map.
  std::int32_t table_row(const BeamScan& scan, double x, double y, double theta) const;
  double weigh(const BeamScan& scan, double x, double y, double theta) const {
    return weigh_row(scan, table_row(scan, x, y, theta), theta);
  }
  double weigh_row(const BeamScan& scan, std::int32_t row, double theta) const;
  // needed_rows_[i] = table_row of particle i, on the pool.
  void find_rows(const BeamScan& scan, const ParticleSet& particles);
  void fill_rows(const std::vector<std::int32_t>& rows);

  BeamModelParams params_;
  std::shared_ptr<const world::OccupancyGrid> grid_;
  ThreadPool* pool_;
  std::unique_ptr<ThreadPool> cores_;  // every core, for casting table rows, when pool_ has fewer
  std::unique_ptr<RayTable> table_;
  std::vector<std::int32_t> needed_rows_;  // the pre-pass's table row per particle
  double max_range_ = -1.0;
  double quantum_ = 0.01;  // metres per bin of the log-probability table
  int bins_ = 0;
  std::vector<float> log_p_;  // [measured bin][expected bin]
  double setup_seconds_ = 0.0;
};

}  // namespace localization
