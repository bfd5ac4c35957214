#pragma once
// Grid ray casting: the distance from a point along a direction to the first
// occupied cell, by exact cell traversal (Amanatides & Woo 1987), so a ray
// from (-4, 0) along +x to a wall whose face is at x = 0 reads exactly 4.0.

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <vector>

#include "world/distance_field.h"
#include "world/occupancy_grid.h"

namespace world {

// Distance in metres to the boundary of the first occupied cell, or nothing
// when the ray leaves the grid or passes max_range first. Starting inside an
// occupied cell reads 0.
//
// With `clearance` (a DistanceField built from `grid`) the ray jumps
// through open space: a cell whose centre is at least 3 cells from any
// occupied cell centre lets it skip ahead by that distance minus 1.5 cells,
// which never passes an occupied cell; near obstacles it traverses cell by
// cell as without, so the answer is the same to rounding (1e-9 m), only
// faster (the beam model's expected-range table casts millions of rays).
// A field of another grid throws std::invalid_argument.
std::optional<double> cast_ray(const OccupancyGrid& grid, const Eigen::Vector2d& origin, double angle_rad,
                               double max_range, const DistanceField* clearance = nullptr);
// The same along the unit direction (dx, dy), for callers that precompute it.
std::optional<double> cast_ray_along(const OccupancyGrid& grid, const Eigen::Vector2d& origin, double dx, double dy,
                                     double max_range, const DistanceField* clearance = nullptr);

// cast_ray_along for callers that cast many rays through one grid (the beam
// model's expected-range table, the occluded-beam check): built once, it
// checks the field once and merges grid and field into one float per cell,
// so each step reads one value; each Direction's constants are computed
// once. The same traversal, step for step and with the same floating-point
// operations, so the same range to the last bit. Holds a copy: the grid
// and field need not outlive it.
class RayCaster {
 public:
  // A unit direction (dx, dy) and its traversal constants.
  struct Direction {
    Direction(double dx, double dy);
    double dx, dy;
    double t_delta_c, t_delta_r;  // ray parameter (cells) per column / row crossed; inf along an axis
    int step_c, step_r;
  };

  // `clearance` (may be null) must be a DistanceField built from `grid`;
  // one of another grid throws std::invalid_argument.
  explicit RayCaster(const OccupancyGrid& grid, const DistanceField* clearance = nullptr);

  // A ray origin in cell units, for casting many rays from one point.
  struct Origin {
    double px, py;  // cells from the grid origin
    int col, row;   // the cell holding it
  };
  Origin origin_of(const Eigen::Vector2d& p) const {
    const double px = (p.x() - origin_.x()) / resolution_, py = (p.y() - origin_.y()) / resolution_;
    return {px, py, static_cast<int>(std::floor(px)), static_cast<int>(std::floor(py))};
  }

  // cast_ray_along(grid, origin, d.dx, d.dy, max_range, clearance).
  std::optional<double> cast(const Eigen::Vector2d& origin, const Direction& d, double max_range) const {
    return cast(origin_of(origin), d, max_range);
  }
  std::optional<double> cast(const Origin& origin, const Direction& d, double max_range) const;
  // Which instructions cast_block uses: the widest the CPU has (kBest:
  // AVX-512, eight rays per vector, else AVX2, four), or one forced (for
  // tests and benchmarks; one the CPU lacks runs the baseline), or x86-64
  // baseline (four rays interleaved; the fallback, which tests compare
  // against).
  enum class Instructions { kBest, kAvx512, kAvx2, kBaseline };
  // Whether this CPU runs `instructions` as asked (kBest and kBaseline: always).
  static bool has(Instructions instructions);
  // The one kBest runs on this CPU.
  static Instructions best();
  // cast(origins[i], d, max_range) into out[i] for i < n: the same ranges,
  // several rays at a time.
  void cast_block(const Origin* origins, std::size_t n, const Direction& d, double max_range,
                  std::optional<double>* out, Instructions instructions = Instructions::kBest) const;

 private:
  std::vector<float> cells_;  // -1 when occupied, else the clearance in metres (0 without a field)
  int width_ = 0, height_ = 0;
  double resolution_ = 0.05, inverse_resolution_ = 20.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
};

}  // namespace world
