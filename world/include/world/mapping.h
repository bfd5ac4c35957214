#pragma once
// Occupancy mapping with known poses (Probabilistic Robotics 9.2, Table 9.1,
// with the inverse sensor model reduced to hit/miss counts): every beam
// counts a miss in each cell it crosses and a hit in the cell where it ends;
// a cell's log-odds is hits * hit_log_odds + misses * miss_log_odds. Beams
// with no return clear up to no_return_range, returns beyond max_range up to
// max_range; neither marks a hit.

#include <cstdint>
#include <vector>

#include "world/measurements.h"
#include "world/occupancy_grid.h"
#include "world/pose2.h"

namespace world {

struct MappingOptions {
  double resolution = 0.05;  // metres per cell
  double margin = 1.0;       // metres of border around everything a beam touched
  // Metres. Returns beyond it are treated as no return: they clear this far
  // and mark nothing (long grazing returns are where laser error is largest).
  double max_range = 30.0;
  // Metres cleared along a beam with no return (a reading >= the scan's
  // range_max), never more than range_max or max_range. A SICK LMS also
  // reports no return off glass and black surfaces indoors, so a long
  // clearing there erases what other scans saw; 0 ignores such beams.
  double no_return_range = 30.0;
  double hit_log_odds = 0.85;    // ln(0.7 / 0.3): a return ends in the cell
  double miss_log_odds = -0.4;   // ln(0.4 / 0.6): a beam passes through the cell
  // Log-odds at or above -> occupied (if hit at least once); at or below ->
  // free; between -> unknown, as are cells no beam touched. Equal thresholds
  // (0) leave no cell unknown once seen: one hit against two misses is occupied.
  double occupied_threshold = 0.0;
  double free_threshold = 0.0;
};

// A scan and the robot's pose (world frame) when it was taken; the laser's
// mounting pose is the scan's sensor_pose.
struct PosedScan {
  Pose2 robot_pose;
  LaserScan scan;
};

// Hit and miss counts on a fixed grid.
class HitMissGrid {
 public:
  // width x height cells of `resolution` metres, cell (0,0)'s lower-left
  // corner at `origin` (as OccupancyGrid).
  HitMissGrid(int width, int height, double resolution, const Eigen::Vector2d& origin);

  // Adds one scan. Parts of beams outside the grid are dropped.
  void add_scan(const Pose2& robot_pose, const LaserScan& scan, const MappingOptions& options);
  // Adds one beam from `from` along world angle `angle_rad`: misses up to
  // `length` metres, and a hit in the last cell when `hit`.
  void add_beam(const Eigen::Vector2d& from, double angle_rad, double length, bool hit);

  std::uint32_t hits(int col, int row) const { return hits_[index(col, row)]; }
  std::uint32_t misses(int col, int row) const { return misses_[index(col, row)]; }
  OccupancyGrid to_occupancy_grid(const MappingOptions& options) const;
  const OccupancyGrid& geometry() const { return shape_; }  // size, resolution, origin (cells unused)

 private:
  std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * shape_.width() + col; }
  OccupancyGrid shape_;
  std::vector<std::uint32_t> hits_, misses_;
};

// The grid covering all beams (clipped to max_range) plus the margin, with
// every scan added. Throws std::invalid_argument for no scans or bad options.
OccupancyGrid build_occupancy_map(const std::vector<PosedScan>& scans, const MappingOptions& options = {});

}  // namespace world
