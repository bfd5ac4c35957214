#pragma once
// How large a grid the readers build: a map file, or a world rasterized
// from geometry, of more cells than this is bad input (a typo in a
// coordinate, 10^6 m, or an image header claiming 10^6 x 10^6 pixels), not
// an allocation to attempt. 5 * 10^7 cells: a 350 m x 350 m floor at 5 cm;
// the grid, its distance field and the filter's tables then take about 1 GB.

#include <cstdint>
#include <optional>
#include <string>

#include "world/geometry.h"
#include "world/occupancy_grid.h"

namespace world {

constexpr double kMaxGridCells = 5.0e7;

// Why a width x height grid cannot be built (empty, or over kMaxGridCells), or nothing.
std::optional<std::string> grid_size_problem(double width_cells, double height_cells);
// The same for rasterize(world, options): also non-finite bounds.
std::optional<std::string> raster_size_problem(const WorldGeometry& world, const RasterizeOptions& options);

}  // namespace world
