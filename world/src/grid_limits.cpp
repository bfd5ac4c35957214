#include "world/grid_limits.h"

#include <cmath>
#include <cstdio>

namespace world {

std::optional<std::string> grid_size_problem(double w, double h) {
  char b[200];
  if (!(w >= 1.0) || !(h >= 1.0)) {
    std::snprintf(b, sizeof b, "expected a map of at least 1 x 1 cells, got %.0f x %.0f", w, h);
    return std::string(b);
  }
  if (w * h > kMaxGridCells) {
    std::snprintf(b, sizeof b, "expected a map of at most %.0e cells, got %.0f x %.0f = %.3g cells", kMaxGridCells, w,
                  h, w * h);
    return std::string(b);
  }
  return std::nullopt;
}

std::optional<std::string> raster_size_problem(const WorldGeometry& world, const RasterizeOptions& o) {
  const Bounds bounds = world.bounds();
  const double res = o.resolution;
  const double w = std::ceil((bounds.size().x() + 2.0 * o.margin) / res) + 1.0;
  const double h = std::ceil((bounds.size().y() + 2.0 * o.margin) / res) + 1.0;
  if (!std::isfinite(w) || !std::isfinite(h) || w * h > kMaxGridCells) {
    char b[240];
    std::snprintf(b, sizeof b,
                  "expected a world of at most %.0e cells at %.3g m per cell, got %.4g m x %.4g m (%.3g cells)",
                  kMaxGridCells, res, bounds.size().x(), bounds.size().y(), w * h);
    return std::string(b);
  }
  return std::nullopt;
}

}  // namespace world
