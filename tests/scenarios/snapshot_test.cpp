#include "scenarios/snapshot.h"

#include <gtest/gtest.h>

#include "world/generators.h"
#include "world/map_canvas.h"

TEST(Snapshot, DrawsParticlesPosesAndLegend) {
  const world::WorldGeometry geometry = world::make_office();
  const world::OccupancyGrid map = world::rasterize(geometry);
  scenarios::SnapshotInput in;
  in.t = 12.5;
  in.title = "test";
  in.map = &map;
  in.geometry = &geometry;
  in.particles = {{5.0, 5.5}, {5.2, 5.5}, {12.0, 5.0}};
  in.weights = {0.5, 0.4, 0.1};
  in.truth = {5.0, 5.5, 0.0};
  in.estimate = {5.1, 5.5, 0.1};
  in.estimate_covariance = Eigen::Matrix2d::Identity() * 0.01;
  in.cameras.push_back({"cam1", {{2, 2}, {4, 2}, {4, 4}, {2, 4}}, true});
  in.detections.push_back({0, "cam1", {3, 3}, Eigen::Matrix2d::Identity() * 0.02, {}});
  const cv::Mat img = scenarios::draw_snapshot(in, 40.0);
  world::MapCanvas reference(map, 40.0);
  ASSERT_EQ(img.size(), reference.image().size());
  // The lone particle at (12, 5) is drawn in the particle colour family (blue-ish).
  const cv::Point2f p = reference.to_pixel({12.0, 5.0});
  const cv::Vec3b px = img.at<cv::Vec3b>(static_cast<int>(p.y), static_cast<int>(p.x));
  EXPECT_GT(px[0], px[2]);
  // The title bar is white with dark text somewhere in it.
  double min_v = 255;
  cv::minMaxLoc(img(cv::Rect(0, 0, 300, 22)).reshape(1), &min_v);
  EXPECT_LT(min_v, 100);
}
