#pragma once
// The likelihood field laser model (Probabilistic Robotics 6.4, Table 6.3) as
// amcl's likelihood_field_prob: the product over beams of
//   p = z_hit * exp(-d^2 / (2 sigma_hit^2)) + z_rand / max_range,
// summed in log space. Max-range readings carry no end point and are skipped.
// The per-cell distance is precomputed as one byte (max_obstacle_distance /
// 255 steps, under 1 cm) and log p read from a 256-entry table: a 30 m x 30 m
// map at 5 cm fits in 400 KB, so scattered particles stay in cache.
//
// d is the distance from the end point's cell to the nearest obstacle
// SURFACE, on both sides of it: half a cell for the free cells and the
// occupied cells along a wall face, growing into open space and into the
// wall alike. amcl measures to occupied cell centres (d = 0 anywhere inside a
// wall), which rewards end points pushed into walls: with 2 cm range noise
// that biased our estimates by 5 cm towards what the laser sees.

#include <cstdint>
#include <memory>
#include <vector>

#include "world/distance_field.h"
#include "world/measurements.h"
#include "world/occupancy_grid.h"

namespace localization {

struct ParticleSet;
struct Headings;
struct FieldKernel;

struct LikelihoodFieldParams {
  double hit_weight = 0.95;            // z_hit, weight of the Gaussian around the nearest obstacle
  double random_weight = 0.05;         // z_rand, weight of the uniform part over [0, max_range]
  double hit_stddev = 0.15;            // sigma_hit, metres
  double max_obstacle_distance = 2.0;  // metres; farther end points count as this far
  int max_beams = 60;                  // beams used per scan, evenly spaced (0: all)
  double max_range = 0.0;              // metres; 0 uses the scan's range_max
  // The tracking field: the same form with these sigma_hit and z_rand,
  // which Mcl weighs by on a precise track (the field above stays for
  // global localization, recovery and augmented MCL's averages;
  // localization/README.md "One field to find the robot, a sharper one to
  // track it"). 0: no tracking field.
  double tracking_hit_stddev = 0.08;   // metres
  double tracking_random_weight = 0.5;  // z_rand of the tracking field
  // Mcl weighs by it only while the moving average of its effective sample
  // size, as a fraction of the count, is at least this.
  double tracking_min_ess_fraction = 0.03;
};

// Which of the model's two fields weighs: the one for finding the robot or
// the sharper one for tracking it (LikelihoodFieldParams::tracking_hit_stddev).
enum class Field { kDefault, kTracking };

// log p at each coded distance, for one maximum range (z_rand / max_range).
struct FieldTables {
  double max_range = 0.0;                    // metres
  float log_p_of_code[256] = {};             // the default field
  float tracking_log_p_of_code[256] = {};    // the tracking field (zeros without one)
  // Both at each code, as one 8-byte entry (the default field's float in
  // the low half): the pair kernel reads and sums the two in one operation.
  double pair_log_p_of_code[256] = {};
};

// One scan as the model reads it: the selected beams' end points (robot
// frame, in cells) and the tables of the scan's maximum range. A value: a
// scan and a copy of it with fewer beams can be weighed side by side.
struct FieldScan {
  std::vector<float> end_x, end_y;
  std::shared_ptr<const FieldTables> tables;
  std::size_t beam_count() const { return end_x.size(); }
  double max_range() const { return tables->max_range; }
};

class LikelihoodFieldModel {
 public:
  LikelihoodFieldModel(const LikelihoodFieldParams& params, const world::OccupancyGrid& grid);

  // Selects the beams of `scan`; builds the tables when its maximum range
  // is not the last scan's (they are kept for the next ones).
  FieldScan read(const world::LaserScan& scan);

  // Sum over the scan's beams of log p by `field`, for a robot at (x, y,
  // theta): the portable kernel (x86-64 baseline, SSE2).
  double log_likelihood(const FieldScan& scan, double x, double y, double theta, Field field = Field::kDefault) const;
  // out[i - begin] = log_likelihood of particle i, for i in [begin, end):
  // on CPUs with AVX2 by the same code built for AVX2, the same bits.
  // `headings`: headings_of(particles), or none (the kernel takes a sincos
  // per particle then); the same bits either way.
  void log_likelihoods(const FieldScan& scan, Field field, const ParticleSet& particles, std::size_t begin,
                       std::size_t end, double* out, const Headings* headings = nullptr) const;
  // out[i - begin] by the default field and tracking_out[i - begin] by the
  // tracking field (has_tracking_field()) in one pass (the end points'
  // cells are found once; the distance codes are shared).
  void log_likelihood_pairs(const FieldScan& scan, const ParticleSet& particles, std::size_t begin, std::size_t end,
                            double* out, double* tracking_out, const Headings* headings = nullptr) const;
  bool has_tracking_field() const { return params_.tracking_hit_stddev > 0.0; }
  const LikelihoodFieldParams& params() const { return params_; }
  // Whether log_likelihoods uses the AVX2 build of the kernel (chosen at
  // construction); false makes it use the portable one (tests compare them).
  bool uses_avx2() const { return use_avx2_; }
  void set_use_avx2(bool use) { use_avx2_ = use && avx2_available(); }
  static bool avx2_available();

  // log p for an end point at distance `distance_m` from the nearest
  // obstacle, for a scan of maximum range `max_range` (exact; the filter
  // reads it quantised to max_obstacle_distance / 255).
  double log_p_at_distance(double distance_m, double max_range) const;
  // The same by the tracking field (has_tracking_field()).
  double tracking_log_p_at_distance(double distance_m, double max_range) const;
  // d of the cell (col, row) in metres (see above).
  double surface_distance(int col, int row) const { return surface_distance_[static_cast<std::size_t>(row) * width_ + col]; }

 private:
  // log(hit_weight N(d; 0, hit_stddev) unnormalised + random_weight / range): either field's mixture.
  double mixture_log_p(double distance_m, double hit_stddev, double random_weight, double max_range) const;
  std::shared_ptr<const FieldTables> build_tables(double max_range) const;
  FieldKernel kernel(const FieldScan& scan, Field field) const;

  LikelihoodFieldParams params_;
  std::vector<float> surface_distance_;  // per cell, row-major as the grid
  std::vector<std::uint8_t> distance_code_;  // per cell: round(d / max_obstacle_distance * 255); then 255 for off-map
  std::shared_ptr<const FieldTables> tables_;  // the last scan's
  double origin_x_ = 0.0, origin_y_ = 0.0, inverse_resolution_ = 1.0;
  int width_ = 0, height_ = 0;
  bool use_avx2_ = false;
};

}  // namespace localization
