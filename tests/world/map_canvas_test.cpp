#include "world/map_canvas.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

using world::OccupancyGrid;

TEST(MapCanvas, PixelMappingByHand) {
  OccupancyGrid g(5, 5, 1.0, {-2.0, 3.0}, OccupancyGrid::kFree);
  g.set(0, 0, OccupancyGrid::kOccupied);  // bottom-left cell
  world::MapCanvas c(g, 10.0);
  ASSERT_EQ(c.image().cols, 50);
  ASSERT_EQ(c.image().rows, 50);
  EXPECT_EQ(c.to_pixel({-2.0, 3.0}), cv::Point2f(0, 50));  // lower-left corner
  EXPECT_EQ(c.to_pixel({3.0, 8.0}), cv::Point2f(50, 0));   // upper-right corner
  EXPECT_LT(c.image().at<cv::Vec3b>(45, 5)[0], 100);       // occupied cell is dark
  EXPECT_EQ(c.image().at<cv::Vec3b>(5, 45)[0], 255);       // free cell is white
}

TEST(MapCanvas, DrawingChangesTheRightPixels) {
  OccupancyGrid g(20, 20, 0.5, {0, 0}, OccupancyGrid::kFree);
  world::MapCanvas c(g, 20.0);
  const cv::Mat before = c.image().clone();
  c.draw_point({5.0, 5.0}, {0, 0, 255}, 3);
  const cv::Point2f p = c.to_pixel({5.0, 5.0});
  EXPECT_EQ(c.image().at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x)), cv::Vec3b(0, 0, 255));
  c.draw_scale_bar();
  c.draw_legend({{"true pose", {0, 160, 0}}});
  c.draw_covariance({3.0, 3.0}, Eigen::Matrix2d::Identity() * 0.25, {255, 0, 0});
  // The 2-sigma circle of a 0.5 m std dev passes 1 m right of its centre.
  const cv::Point2f e = c.to_pixel({4.0, 3.0});
  EXPECT_EQ(c.image().at<cv::Vec3b>(static_cast<int>(e.y), static_cast<int>(e.x))[0], 255);
  EXPECT_GT(cv::norm(before, c.image(), cv::NORM_L1), 0.0);
}

// draw_dot against cv::circle (draw_point) on a noisy background, dots
// apart and at the borders: the same pixels change, each within 2 levels.
TEST(MapCanvas, DotsAreCvCirclesWithinTwoLevels) {
  OccupancyGrid g(40, 30, 0.05, {0, 0}, OccupancyGrid::kFree);
  world::MapCanvas fast(g, 100.0), reference(g, 100.0);  // 200 x 150 px
  cv::RNG rng(7);
  rng.fill(fast.image(), cv::RNG::UNIFORM, 0, 256);
  fast.image().copyTo(reference.image());
  const cv::Mat background = fast.image().clone();
  int dots = 0;
  for (int gx = 0; gx <= 20; ++gx)
    for (int gy = 0; gy <= 15; ++gy) {
      // Every 10 px, with sub-pixel offsets; the first and last rows and
      // columns hang over the edge.
      const Eigen::Vector2d p(0.1 * gx + 0.003 * (gy % 5), 0.1 * gy + 0.004 * (gx % 4));
      const cv::Scalar colour(rng.uniform(0, 256), rng.uniform(0, 256), rng.uniform(0, 256));
      const int radius = 1 + (gx + gy) % 3;
      fast.draw_dot(p, colour, radius);
      reference.draw_point(p, colour, radius);
      ++dots;
    }
  ASSERT_GT(dots, 300);
  cv::Mat fast_changed, reference_changed, difference;
  cv::compare(fast.image(), background, fast_changed, cv::CMP_NE);
  cv::compare(reference.image(), background, reference_changed, cv::CMP_NE);
  cv::absdiff(fast.image(), reference.image(), difference);
  double worst = 0.0;
  cv::minMaxLoc(difference.reshape(1), nullptr, &worst);
  // cv::circle blends some edge pixels twice (two edges of its polygon meet
  // there), rounding each time; draw_dot blends once: up to 2 levels apart.
  EXPECT_LE(worst, 2.0);
  // Where cv::circle changed a pixel, draw_dot did too.
  cv::Mat reference_only;
  cv::bitwise_and(reference_changed, ~fast_changed, reference_only);
  // Only the faintest edge pixels (coverage 4 of 255, about 4 a dot) move a
  // channel by under one level, where the two roundings can disagree: with
  // random colours about 1 in 16 of them has a channel that close, so at
  // most about 20 here (measured: none).
  EXPECT_LE(cv::countNonZero(reference_only.reshape(1)), 20);
  EXPECT_GT(cv::countNonZero(fast_changed.reshape(1)), 5 * dots);
}
