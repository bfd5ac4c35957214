#include "scenarios/snapshot.h"

#include <gtest/gtest.h>

#include <vector>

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

  // Pixels of exactly `bgr` within `radius` pixels of a world point.
  const auto count_near = [&](const cv::Mat& m, const Eigen::Vector2d& at, const cv::Vec3b& bgr, int radius) {
    const cv::Point2f c = reference.to_pixel(at);
    int n = 0;
    for (int y = static_cast<int>(c.y) - radius; y <= static_cast<int>(c.y) + radius; ++y)
      for (int x = static_cast<int>(c.x) - radius; x <= static_cast<int>(c.x) + radius; ++x)
        if (y >= 0 && x >= 0 && y < m.rows && x < m.cols && m.at<cv::Vec3b>(y, x) == bgr) ++n;
    return n;
  };
  const cv::Vec3b kParticle(200, 90, 20), kTruth(0, 150, 0), kEstimate(0, 0, 220);

  // Particles: the lone light one at (12, 5) in the particle colour family,
  // and gone when there are no particles; the heaviest in the full colour.
  const cv::Point2f lone = reference.to_pixel({12.0, 5.0});
  const cv::Vec3b px = img.at<cv::Vec3b>(static_cast<int>(lone.y), static_cast<int>(lone.x));
  EXPECT_GT(px[0], px[2]);
  EXPECT_GT(count_near(img, {5.2, 5.5}, kParticle, 3) + count_near(img, {5.0, 5.5}, kParticle, 3), 0);
  scenarios::SnapshotInput no_particles = in;
  no_particles.particles.clear();
  no_particles.weights.clear();
  const cv::Mat bare = scenarios::draw_snapshot(no_particles, 40.0);
  EXPECT_NE(bare.at<cv::Vec3b>(static_cast<int>(lone.y), static_cast<int>(lone.x)), px);

  // Poses: the true pose in its green and the estimate in its red, each at
  // its place (the arrows are 0.6 m = 24 px long), not elsewhere.
  EXPECT_GT(count_near(img, {5.0, 5.5}, kTruth, 6), 0);
  EXPECT_GT(count_near(img, {5.4, 5.53}, kEstimate, 6), 0);
  EXPECT_EQ(count_near(img, {12.0, 5.0}, kTruth, 20) + count_near(img, {12.0, 5.0}, kEstimate, 20), 0);

  // The legend, top right below the title bar: one swatch per entry, in
  // order, 18 px apart from y = 44 (world::MapCanvas::draw_legend).
  const std::vector<cv::Vec3b> legend{kParticle,           kTruth,           kEstimate,         {0, 140, 255},
                                      {90, 190, 90},       {180, 60, 160},   {160, 0, 200}};
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const int y = 44 + 18 * static_cast<int>(i);
    bool found = false;
    for (int x = img.cols - 300; x < img.cols && !found; ++x) found = img.at<cv::Vec3b>(y, x) == legend[i];
    EXPECT_TRUE(found) << "legend entry " << i << " at y " << y;
  }

  // The title bar is white with dark text somewhere in it.
  double min_v = 255;
  cv::minMaxLoc(img(cv::Rect(0, 0, 300, 22)).reshape(1), &min_v);
  EXPECT_LT(min_v, 100);
}
