#pragma once
// Occupancy grid in the ROS convention: cell values -1 unknown, 0 free, 100
// occupied; row 0 is the bottom row (lowest y), so cell (col, row) covers
// [origin.x + col*res, +res) x [origin.y + row*res, +res).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "world/geometry.h"

namespace world {

struct CellIndex {
  int col = 0;
  int row = 0;
};

class OccupancyGrid {
 public:
  static constexpr std::int8_t kUnknown = -1;
  static constexpr std::int8_t kFree = 0;
  static constexpr std::int8_t kOccupied = 100;

  OccupancyGrid() = default;
  // All cells start as `fill`. resolution in metres per cell, > 0.
  OccupancyGrid(int width, int height, double resolution, Eigen::Vector2d origin, std::int8_t fill = kFree);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }  // world position of cell (0,0)'s lower-left corner
  const std::vector<std::int8_t>& cells() const { return cells_; }

  bool in_bounds(int col, int row) const { return col >= 0 && row >= 0 && col < width_ && row < height_; }
  std::int8_t at(int col, int row) const { return cells_[static_cast<std::size_t>(row) * width_ + col]; }
  void set(int col, int row, std::int8_t value) { cells_[static_cast<std::size_t>(row) * width_ + col] = value; }

  CellIndex cell_of(const Eigen::Vector2d& world_point) const;  // may be out of bounds
  Eigen::Vector2d cell_center(int col, int row) const;

  // Out-of-bounds points are unknown.
  std::int8_t value_at(const Eigen::Vector2d& world_point) const;
  bool is_free(const Eigen::Vector2d& world_point) const { return value_at(world_point) == kFree; }
  bool is_occupied(const Eigen::Vector2d& world_point) const { return value_at(world_point) == kOccupied; }

  Eigen::Vector2d min_corner() const { return origin_; }
  Eigen::Vector2d max_corner() const { return origin_ + Eigen::Vector2d(width_, height_) * resolution_; }
  std::size_t count(std::int8_t value) const;

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<std::int8_t> cells_;
};

struct RasterizeOptions {
  double resolution = 0.05;  // metres per cell
  double margin = 0.5;       // metres of border around the world's bounds
  // Free cells connected to the grid border (outside the building) become
  // unknown, so global localization samples only inside; kept free when the
  // world is not enclosed (the flood would reach every free cell).
  bool outside_unknown = true;
};

// A cell is occupied when its centre lies in a footprint or a footprint's
// edge passes through its interior (so walls thinner than a cell survive).
OccupancyGrid rasterize(const WorldGeometry& world, const RasterizeOptions& options = {});

// The inverse, for maps without geometry (map_server maps): occupied cells as
// axis-aligned boxes of `height` metres, runs merged along rows and then
// across rows of equal extent, so a wall becomes a few boxes, not thousands.
WorldGeometry geometry_from_grid(const OccupancyGrid& grid, double height = 2.0);

}  // namespace world
