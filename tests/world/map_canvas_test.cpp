#include "world/map_canvas.h"

#include <gtest/gtest.h>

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
