#pragma once
// Negative detections (the paper's future work): a camera that is on and
// processes a frame without finding the robot makes every pose in its view
// less likely, by the probability that it would have missed the robot there.
// Precomputed once per camera on the map's lattice, so a frame costs one cell
// lookup per particle:
//   factor(cell) = max(1 - p_detect(cell), min_miss_factor), 1 outside the view.
// Here in world because two libraries that may not link each other share
// it: cameras::CameraPipeline builds it, the filter's non-detection model
// reads it (docs/decisions/0035).

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "world/occupancy_grid.h"

namespace world {

struct VisibilityRasterParams {
  // Probability that the detector finds the robot in a frame where it is in
  // view (cameras/README.md measures 0.995 of eligible frames). No default:
  // it is the detector's figure, not the filter's.
  double detection_rate = 0.0;
  // The factor never falls below this, in (0, 1]: people and other moving
  // obstacles may hide a robot that is in view, and frames are not
  // independent. localization/README.md "Camera detections" for the choice.
  double min_miss_factor = 0.05;
  // Raster cell = this many map cells along each axis (>= 1), on the map's
  // lattice: a coarser raster for a large view.
  int map_cells_per_cell = 1;
};

class VisibilityRaster {
 public:
  using Ring = std::vector<Eigen::Vector2d>;  // world frame, metres, either orientation

  // The region is the camera's visible floor (cameras::visible_floor_region):
  // a cell is in view when its centre is inside more outer rings than holes
  // (islands in holes are outer rings again, as in cameras::FloorRegion).
  // `rate_factor`, when given, multiplies detection_rate at each cell centre
  // (e.g. falling with distance from the camera); results are clamped to [0, 1].
  // Throws std::invalid_argument for parameters out of range.
  VisibilityRaster(std::string camera_id, const std::vector<Ring>& outer, const std::vector<Ring>& holes,
                   const world::OccupancyGrid& map, const VisibilityRasterParams& params,
                   const std::function<double(const Eigen::Vector2d&)>& rate_factor = {});

  // The lookup as a plain value, copied into the filter's loop so that its
  // stores to the weights cannot alias it (9 -> 4 ns per particle at 2000,
  // against calling through the raster).
  struct Lookup {
    double origin_x, origin_y, inverse_resolution;
    std::int64_t width, height, stride;
    const std::uint8_t* codes;
    const double* factors;      // 256, code 0: 1
    const double* log_factors;  // 256, code 0: 0

    std::uint8_t code_at(double x, double y) const {
      const std::int64_t col = cell_of((x - origin_x) * inverse_resolution);
      const std::int64_t row = cell_of((y - origin_y) * inverse_resolution);
      // Branch-free: scattered particles fall in and out of the raster at
      // random, and mispredicted branches here cost 3-6 ns per particle.
      const bool inside = (static_cast<std::uint64_t>(col) < static_cast<std::uint64_t>(width)) &
                          (static_cast<std::uint64_t>(row) < static_cast<std::uint64_t>(height));
      const std::int64_t mask = -static_cast<std::int64_t>(inside);
      return static_cast<std::uint8_t>(codes[(row * stride + col) & mask] & mask);
    }
    // floor(f) for 0 <= f < 1e9, negative for any f < 0; NaN and huge
    // values clamp to +-1e9, so the conversion stays defined. Written with
    // std::min only, which compiles to minsd (GCC made std::max a branch).
    static std::int64_t cell_of(double f) {
      const double clamped = std::min(1e9, -std::min(1e9, -f));
      return static_cast<std::int64_t>(clamped + 1.0) - 1;  // truncates towards 0: -1 for f in [-1, 0)
    }
  };
  Lookup lookup() const {
    return {origin_x_, origin_y_, inverse_resolution_, width_, height_, width_, codes_.data(), factor_, log_factor_};
  }
  // log(factor) and factor at a world point (0 and 1 outside the view).
  double log_miss_factor(double x, double y) const { return log_factor_[lookup().code_at(x, y)]; }
  double miss_factor(double x, double y) const { return factor_[lookup().code_at(x, y)]; }
  // p_detect at a world point (0 outside the view).
  double detection_probability(const Eigen::Vector2d& p) const;
  bool in_view(const Eigen::Vector2d& p) const { return detection_probability(p) > 0.0; }

  const std::string& camera_id() const { return camera_id_; }
  const VisibilityRasterParams& params() const { return params_; }
  // The raster covers the region's bounding box only, snapped outwards to the lattice.
  Eigen::Vector2d origin() const { return {origin_x_, origin_y_}; }
  double resolution() const { return 1.0 / inverse_resolution_; }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t cells_in_view() const { return cells_in_view_; }

 private:
  // Fills codes_ and the tables from each cell's factor (< 0: not in view).
  void encode(const std::vector<double>& factor);
  std::string camera_id_;
  VisibilityRasterParams params_;
  double origin_x_ = 0.0, origin_y_ = 0.0, inverse_resolution_ = 1.0;
  int width_ = 1, height_ = 1;  // an empty region: one cell, not in view
  std::size_t cells_in_view_ = 0;
  std::vector<float> detect_;  // p_detect per cell, row-major, row 0 lowest y (not on the hot path)
  // One byte per cell indexing the factor tables (code 0: not in view), so
  // a 15 m x 30 m view at 5 cm is 180 KB and stays in L2 for scattered
  // particles (floats were 4x that and 3x slower at 100 000 particles).
  // Exact when the view has at most 255 distinct factors (a constant
  // detection rate has one); else log(factor) rounded to 1/254 of its range.
  std::vector<std::uint8_t> codes_;
  double log_factor_[256] = {};  // code 0: log 1
  double factor_[256] = {1.0};
};

}  // namespace world
