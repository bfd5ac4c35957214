// The filter's negative update with a camera's visibility raster: the
// factor applied, the fast update against the generic hook, and an empty
// view against an unseen one.
#include <gtest/gtest.h>

#include <cmath>

#include "localization/mcl.h"
#include "office_driver.h"
#include "raster_views.h"
#include "world/geometry.h"
#include "world/random.h"
#include "world/visibility_raster.h"

namespace localization {
namespace {

using localization_test::office_grid;
using localization_test::small_config;
using world::VisibilityRaster;
using world::VisibilityRasterParams;
using Ring = VisibilityRaster::Ring;

using testing_util::box;
using testing_util::rate;

TEST(NegativeUpdate, NegativeUpdateMultipliesByTheFactor) {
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

TEST(NegativeUpdate, FastUpdateEqualsTheGenericHook) {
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

TEST(NegativeUpdate, HypothesisInAnEmptyViewLosesToTheUnseenOne) {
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
