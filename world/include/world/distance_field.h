#pragma once
// Distance from every cell centre to the nearest occupied cell centre, in
// metres (OpenCV's exact Euclidean distance transform), capped at max_distance.
// Built once; the likelihood-field laser model reads it per beam.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "world/occupancy_grid.h"

namespace world {

class DistanceField {
 public:
  DistanceField() = default;
  // Unknown cells count as not occupied. A grid with no occupied cell gives
  // max_distance everywhere.
  DistanceField(const OccupancyGrid& grid, double max_distance);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Eigen::Vector2d& origin() const { return origin_; }
  double max_distance() const { return max_distance_; }
  // Row-major, row 0 at the bottom, as OccupancyGrid.
  const std::vector<float>& data() const { return data_; }

  float at(int col, int row) const { return data_[static_cast<std::size_t>(row) * width_ + col]; }
  // Distance at the cell holding `p`; max_distance outside the grid.
  float distance(const Eigen::Vector2d& p) const {
    const int c = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
    const int r = static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
    if (c < 0 || r < 0 || c >= width_ || r >= height_) return static_cast<float>(max_distance_);
    return at(c, r);
  }

 private:
  int width_ = 0, height_ = 0;
  double resolution_ = 0.05;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double max_distance_ = 0.0;
  std::vector<float> data_;
};

}  // namespace world
