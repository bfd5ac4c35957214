#pragma once
// The map's free cells, where uniform samples go (global initialization,
// augmented MCL's random samples, a collapse's fresh start).

#include <cstddef>
#include <memory>
#include <vector>

#include "world/occupancy_grid.h"
#include "world/random.h"

namespace localization {

class FreeSpace {
 public:
  // Throws std::invalid_argument for no map or a map without free cells.
  explicit FreeSpace(std::shared_ptr<const world::OccupancyGrid> map);

  // A pose uniform over the free cells (a cell, then a point in it) with a
  // uniform heading in [-pi, pi): four draws of `rng`, in that order.
  void uniform_pose(world::Mt19937_64& rng, double& x, double& y, double& theta) const;
  const world::OccupancyGrid& map() const { return *map_; }
  std::size_t cell_count() const { return free_cells_.size(); }

 private:
  std::shared_ptr<const world::OccupancyGrid> map_;
  std::vector<std::size_t> free_cells_;  // row-major indices
};

}  // namespace localization
