// The negative detections' raster (world::VisibilityRaster) against its
// polygons: the factor inside, outside and in holes, the cells against the
// polygon, the quantised rates, and the parameters refused.
#include "world/visibility_raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "raster_views.h"
#include "world/generators.h"
#include "world/occupancy_grid.h"
#include "world/random.h"

namespace world {
namespace {

using Ring = VisibilityRaster::Ring;

// The default office on its 5 cm lattice.
std::shared_ptr<const OccupancyGrid> office_grid() {
  static const auto grid = std::make_shared<const OccupancyGrid>(rasterize(make_office()));
  return grid;
}

using testing_util::box;
using testing_util::rate;

TEST(VisibilityRaster, FactorInsideOutsideAndInHoles) {
  // A room 2..6 x 1..3.5 with a pillar's shadow 3..4 x 2..3, and an island
  // 3.4..3.6 x 2.4..2.6 seen through a gap in that shadow.
  const VisibilityRaster r("cam", {box(2, 1, 6, 3.5), box(3.4, 2.4, 3.6, 2.6)}, {box(3, 2, 4, 3)}, *office_grid(), rate(0.995));
  EXPECT_NEAR(r.log_miss_factor(5, 1.5), std::log(0.05), 1e-7);  // 1 - 0.995 = 0.005, floored
  EXPECT_NEAR(r.miss_factor(5, 1.5), 0.05, 1e-7);
  EXPECT_EQ(r.log_miss_factor(1, 1.5), 0.0);    // outside
  EXPECT_EQ(r.log_miss_factor(3.2, 2.2), 0.0);  // in the hole
  EXPECT_NEAR(r.miss_factor(3.5, 2.5), 0.05, 1e-7);  // the island
  EXPECT_EQ(r.log_miss_factor(NAN, 2.0), 0.0);
  EXPECT_EQ(r.log_miss_factor(1e300, -1e300), 0.0);
  EXPECT_NEAR(r.detection_probability({5, 1.5}), 0.995, 1e-7);
  // Above the floor the factor is 1 - p.
  const VisibilityRaster half("cam", {box(2, 1, 6, 3.5)}, {}, *office_grid(), rate(0.6));
  EXPECT_NEAR(half.miss_factor(5, 1.5), 0.4, 1e-7);
  // Cells: 80 x 50 at 5 cm, minus 20 x 20 of hole, plus 4 x 4 of island.
  EXPECT_EQ(r.cells_in_view(), 80u * 50u - 400u + 16u);
}

double distance_to_rings(const Eigen::Vector2d& p, const std::vector<Ring>& rings) {
  double best = INFINITY;
  for (const Ring& ring : rings)
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector2d a = ring[i], b = ring[(i + 1) % ring.size()];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
  return best;
}

TEST(VisibilityRaster, MatchesThePolygonWithinOneCell) {
  // A camera's wedge of floor with a notch, and a shadow in it.
  const std::vector<Ring> outer{{{3.0, 1.0}, {12.0, 2.5}, {10.5, 7.7}, {7.0, 4.0}, {4.1, 6.9}}};
  const std::vector<Ring> holes{{{8.0, 3.0}, {9.5, 3.2}, {9.0, 4.4}}};
  for (const int coarse : {1, 4}) {
    VisibilityRasterParams p = rate(0.995);
    p.map_cells_per_cell = coarse;
    const VisibilityRaster r("cam", outer, holes, *office_grid(), p);
    const double cell = office_grid()->resolution() * coarse;
    EXPECT_NEAR(r.resolution(), cell, 1e-12);
    // On the map's lattice.
    const Eigen::Vector2d shift = (r.origin() - office_grid()->origin()) / cell;
    EXPECT_NEAR(shift.x(), std::round(shift.x()), 1e-9);
    EXPECT_NEAR(shift.y(), std::round(shift.y()), 1e-9);
    std::mt19937_64 rng(11);
    int disagree = 0;
    for (int k = 0; k < 20000; ++k) {
      const Eigen::Vector2d q(2.0 + 11.0 * world::uniform01(rng), 0.5 + 8.0 * world::uniform01(rng));
      const bool truth = world::point_in_polygon(q, outer[0]) && !world::point_in_polygon(q, holes[0]);
      if (truth == r.in_view(q)) continue;
      ++disagree;
      ASSERT_LE(distance_to_rings(q, {outer[0], holes[0]}), cell * std::sqrt(0.5) + 1e-9) << q.transpose();
    }
    EXPECT_GT(disagree, 0);  // the test would see a wrong cell
  }
}

TEST(VisibilityRaster, ManyDistinctRatesAreQuantisedWithinOnePercent) {
  // A rate falling with distance from a camera at (2, 1): > 255 values.
  const auto falloff = [](const Eigen::Vector2d& p) { return std::exp(-0.3 * (p - Eigen::Vector2d(2, 1)).norm()); };
  const VisibilityRaster r("cam", {box(2, 1, 8, 4)}, {}, *office_grid(), rate(0.995), falloff);
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(2.1, 1.1), Eigen::Vector2d(4.33, 2.71), Eigen::Vector2d(7.9, 3.9)}) {
    const Eigen::Vector2d centre = office_grid()->cell_center(office_grid()->cell_of(q).col, office_grid()->cell_of(q).row);
    const double expected = std::max(1.0 - 0.995 * falloff(centre), 0.05);
    EXPECT_NEAR(r.miss_factor(q.x(), q.y()) / expected, 1.0, 0.01) << q.transpose();
    EXPECT_NEAR(r.detection_probability(q), 0.995 * falloff(centre), 1e-6);
  }
}

TEST(VisibilityRaster, RejectsBadParameters) {
  EXPECT_THROW(VisibilityRaster("c", {box(2, 1, 6, 3)}, {}, *office_grid(), rate(1.5)), std::invalid_argument);
  EXPECT_THROW(VisibilityRaster("c", {box(2, 1, 6, 3)}, {}, *office_grid(), rate(0.9, 0.0)), std::invalid_argument);
  VisibilityRasterParams p = rate(0.9);
  p.map_cells_per_cell = 0;
  EXPECT_THROW(VisibilityRaster("c", {box(2, 1, 6, 3)}, {}, *office_grid(), p), std::invalid_argument);
  const VisibilityRaster empty("c", {}, {}, *office_grid(), rate(0.9));
  EXPECT_EQ(empty.log_miss_factor(5, 2), 0.0);
}

}  // namespace
}  // namespace world
