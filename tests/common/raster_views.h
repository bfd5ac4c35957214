#pragma once
// Camera views for the visibility raster's tests: a detection rate and an
// axis-aligned box of floor (world and localization tests alike).

#include "world/visibility_raster.h"

namespace testing_util {

inline world::VisibilityRasterParams rate(double detection_rate, double min_miss_factor = 0.05) {
  world::VisibilityRasterParams p;
  p.detection_rate = detection_rate;
  p.min_miss_factor = min_miss_factor;
  return p;
}

inline world::VisibilityRaster::Ring box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

}  // namespace testing_util
