#include "localization/free_space.h"

#include "world/pose2.h"

#include <cmath>
#include <stdexcept>

namespace localization {

FreeSpace::FreeSpace(std::shared_ptr<const world::OccupancyGrid> map) : map_(std::move(map)) {
  if (!map_) throw std::invalid_argument("Mcl: no map");
  for (std::size_t i = 0; i < map_->cells().size(); ++i)
    if (map_->cells()[i] == world::OccupancyGrid::kFree) free_cells_.push_back(i);
  if (free_cells_.empty()) throw std::invalid_argument("Mcl: the map has no free cell");
}

void FreeSpace::uniform_pose(world::Mt19937_64& rng, double& x, double& y, double& theta) const {
  const std::size_t i = free_cells_[world::uniform_index(rng, free_cells_.size())];
  const int w = map_->width();
  const double res = map_->resolution();
  x = map_->origin().x() + (static_cast<double>(i % w) + world::uniform01(rng)) * res;
  y = map_->origin().y() + (static_cast<double>(i / w) + world::uniform01(rng)) * res;
  theta = world::normalize_angle(-M_PI + 2.0 * M_PI * world::uniform01(rng));
}

}  // namespace localization
