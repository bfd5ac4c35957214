// Negative detections: the raster against its polygons, the factor, and the
// filter's fast update against the generic hook.
#include "localization/sensor/visibility_raster.h"

#include <gtest/gtest.h>

#include <cmath>

#include "localization/mcl.h"
#include "office_driver.h"
#include "world/geometry.h"
#include "world/random.h"

namespace localization {
namespace {

using localization_test::office_grid;
using Ring = VisibilityRaster::Ring;

using localization_test::small_config;

VisibilityRasterParams rate(double detection_rate, double min_miss_factor = 0.05) {
  VisibilityRasterParams p;
  p.detection_rate = detection_rate;
  p.min_miss_factor = min_miss_factor;
  return p;
}

Ring box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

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

TEST(VisibilityRaster, NegativeUpdateMultipliesByTheFactor) {
  Mcl mcl(small_config(), office_grid(), 7);
  mcl.initialize_global();
  const VisibilityRaster r("cam", {box(2, 1, 9, 4)}, {box(4, 2, 5, 3)}, *office_grid(), rate(0.8));
  ASSERT_TRUE(mcl.apply_negative_detection(r, 0.0));
  // Uniform before: log-weight differences are the log factors, 0 or log 0.2.
  const std::vector<double>& lw = mcl.particles().log_weight;
  std::size_t out_index = mcl.size();
  for (std::size_t i = 0; i < mcl.size(); ++i)
    if (!r.in_view({mcl.xs()[i], mcl.ys()[i]})) out_index = i;
  ASSERT_LT(out_index, mcl.size());
  std::size_t inside = 0;
  for (std::size_t i = 0; i < mcl.size(); ++i) {
    const bool in = r.in_view({mcl.xs()[i], mcl.ys()[i]});
    inside += in;
    EXPECT_NEAR(lw[i] - lw[out_index], in ? std::log(0.2) : 0.0, 1e-9);
  }
  EXPECT_GT(inside, 20u);
  double sum = 0.0;
  for (double w : mcl.weights()) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(mcl.negative_detection_count(), 1u);
}

TEST(VisibilityRaster, FastUpdateEqualsTheGenericHook) {
  // Several frames, one batched call, with odometry since the update and a
  // capture stamp 0.2 s back: the same weights as apply_log_likelihood_at.
  const VisibilityRaster a("a", {box(2, 1, 9, 4)}, {}, *office_grid(), rate(0.995));
  const VisibilityRaster b("b", {box(6, 2, 14, 9)}, {box(10, 5, 11, 6)}, *office_grid(), rate(0.7));
  auto run = [&](bool fast) {
    Mcl mcl(small_config(), office_grid(), 8);
    mcl.initialize_global();
    for (int k = 0; k <= 5; ++k) mcl.on_odometry({0.1 * k, world::Pose2(0.03 * k, 0.01 * k, 0.05 * k)});
    const auto hook = [](const VisibilityRaster& r) {
      return [&r](const world::Pose2& p) { return r.log_miss_factor(p.x, p.y); };
    };
    if (fast) {
      mcl.apply_negative_detection(a, 0.3);
      mcl.apply_negative_detections({&a, &b}, 0.35);
    } else {
      mcl.apply_log_likelihood_at(0.3, hook(a));
      mcl.apply_log_likelihood_at(0.35, hook(a));
      mcl.apply_log_likelihood_at(0.35, hook(b));
    }
    return mcl.particles().log_weight;
  };
  const std::vector<double> fast = run(true), generic = run(false);
  for (std::size_t i = 0; i < fast.size(); ++i) ASSERT_NEAR(fast[i], generic[i], 1e-9) << i;
}

TEST(VisibilityRaster, HypothesisInAnEmptyViewLosesToTheUnseenOne) {
  // Two equally weighted clusters, (4, 2) inside a camera's view and (16, 2)
  // outside; three frames without the robot leave 0.05^3 of the one in view.
  MclConfig c = small_config();
  Mcl mcl(c, office_grid(), 9);
  mcl.initialize_global();
  mcl.apply_log_likelihood([](const world::Pose2& p) {
    const bool near_a = (p.translation() - Eigen::Vector2d(4, 2)).norm() < 1.0;
    const bool near_b = (p.translation() - Eigen::Vector2d(16, 2)).norm() < 1.0;
    return near_a || near_b ? 0.0 : -INFINITY;
  });
  const VisibilityRaster r("cam", {box(2, 0.5, 6, 4)}, {}, *office_grid(), rate(0.995));
  double in_view_before = 0.0, in_view_after = 0.0;
  std::vector<double> w = mcl.weights();
  for (std::size_t i = 0; i < w.size(); ++i) in_view_before += r.in_view({mcl.xs()[i], mcl.ys()[i]}) ? w[i] : 0.0;
  for (int k = 0; k < 3; ++k) mcl.apply_negative_detection(r, 0.0);
  w = mcl.weights();
  for (std::size_t i = 0; i < w.size(); ++i) in_view_after += r.in_view({mcl.xs()[i], mcl.ys()[i]}) ? w[i] : 0.0;
  const double odds_before = in_view_before / (1 - in_view_before), odds_after = in_view_after / (1 - in_view_after);
  EXPECT_NEAR(odds_after / odds_before, std::pow(0.05, 3), 1e-9);
}

}  // namespace
}  // namespace localization
