#include "scenarios/snapshot.h"

#include <gtest/gtest.h>

#include <cmath>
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
  // Particles, true pose and estimate apart, so that none hides another.
  in.particles = {{8.0, 5.5}, {8.2, 5.5}, {12.0, 5.0}};
  in.weights = {0.5, 0.4, 0.1};
  in.truth = {5.0, 5.5, M_PI / 2};  // its arrow up, the estimate's to the right
  in.estimate = {5.1, 5.5, 0.1};
  in.estimate_covariance = Eigen::Matrix2d::Identity() * 0.01;
  in.cameras.push_back({"cam1", {{2, 2}, {4, 2}, {4, 4}, {2, 4}}, true});
  in.detections.push_back({0, "cam1", {3, 3}, Eigen::Matrix2d::Identity() * 0.02, {}});
  const cv::Mat img = scenarios::draw_snapshot(in, 40.0);
  world::MapCanvas reference(map, 40.0);
  ASSERT_EQ(img.size(), reference.image().size());

  // Pixels of a colour family within `radius` pixels of a world point.
  const auto count_near = [&](const cv::Mat& m, const Eigen::Vector2d& at, auto is_family, int radius) {
    const cv::Point2f c = reference.to_pixel(at);
    int n = 0;
    for (int y = static_cast<int>(c.y) - radius; y <= static_cast<int>(c.y) + radius; ++y)
      for (int x = static_cast<int>(c.x) - radius; x <= static_cast<int>(c.x) + radius; ++x)
        if (y >= 0 && x >= 0 && y < m.rows && x < m.cols && is_family(m.at<cv::Vec3b>(y, x))) ++n;
    return n;
  };
  // Colours of scenarios/src/snapshot.cpp: particles blue (200, 90, 20),
  // true pose green (0, 150, 0), estimate red (0, 0, 220), BGR.
  const auto blue = [](const cv::Vec3b& p) { return p[0] > p[2] + 80; };
  const auto green = [](const cv::Vec3b& p) { return p[1] > p[0] + 60 && p[1] > p[2] + 60; };
  const auto red = [](const cv::Vec3b& p) { return p[2] > p[0] + 80 && p[2] > p[1] + 80; };
  const cv::Vec3b kParticle(200, 90, 20), kTruth(0, 150, 0), kEstimate(0, 0, 220);

  // Particles: each one in the particle colour, light or heavy; none when
  // there are no particles.
  for (const Eigen::Vector2d& p : in.particles) EXPECT_GT(count_near(img, p, blue, 1), 0) << p.transpose();
  scenarios::SnapshotInput no_particles = in;
  no_particles.particles.clear();
  no_particles.weights.clear();
  const cv::Mat bare = scenarios::draw_snapshot(no_particles, 40.0);
  for (const Eigen::Vector2d& p : in.particles) EXPECT_EQ(count_near(bare, p, blue, 1), 0) << p.transpose();

  // Poses: the true pose's arrow in green along its heading (up), the
  // estimate's in red along its own (right); arrows are 0.6 m = 24 px long.
  EXPECT_GT(count_near(img, {5.0, 5.85}, green, 3), 0);
  EXPECT_GT(count_near(img, {5.45, 5.53}, red, 3), 0);
  EXPECT_EQ(count_near(img, {12.0, 5.0}, green, 20) + count_near(img, {12.0, 5.0}, red, 20), 0);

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

// A camera view this localizer counted an empty frame of is shaded darker
// than a plain field of view (the negative region of issue 13).
TEST(Snapshot, NegativeViewIsShadedDarkerThanAPlainView) {
  const world::WorldGeometry geometry = world::make_office();
  const world::OccupancyGrid map = world::rasterize(geometry);
  scenarios::SnapshotInput in;
  in.map = &map;
  in.geometry = &geometry;
  in.cameras.push_back({"plain", {{2, 2}, {4, 2}, {4, 4}, {2, 4}}, true, false});
  in.cameras.push_back({"empty", {{6, 2}, {8, 2}, {8, 4}, {6, 4}}, true, true});
  const cv::Mat img = scenarios::draw_snapshot(in, 40.0);
  world::MapCanvas reference(map, 40.0);
  const auto brightness = [&](const Eigen::Vector2d& at) {
    const cv::Vec3b p = img.at<cv::Vec3b>(reference.to_pixel(at));
    return p[0] + p[1] + p[2];
  };
  // Inside the rooms' free floor, away from furniture: only the shading differs.
  EXPECT_LT(brightness({7.0, 2.6}) + 60, brightness({3.0, 2.6}));
}

// One painter over a run's snapshots gives each picture draw_snapshot's
// pixels: the layers it keeps are redrawn when what they show changes.
TEST(Snapshot, PainterDrawsDrawSnapshotsPixelsAsTheSceneChanges) {
  const world::WorldGeometry geometry = world::make_office();
  const world::OccupancyGrid map = world::rasterize(geometry);
  const world::WorldGeometry other_geometry = world::make_symmetric_corridor();
  const world::OccupancyGrid other_map = world::rasterize(other_geometry);
  scenarios::SnapshotInput in;
  in.map = &map;
  in.geometry = &geometry;
  in.particles = {{8.0, 5.5}, {8.2, 5.5}};
  in.weights = {0.6, 0.4};
  in.truth = {5.0, 5.5, 0.3};
  in.estimate = {5.1, 5.4, 0.2};
  in.true_path = {{2.0, 5.0}, {3.0, 5.2}, {5.0, 5.5}};
  in.estimated_path = {{2.1, 5.0}, {3.1, 5.1}};
  in.cameras.push_back({"cam1", {{2, 2}, {4, 2}, {4, 4}, {2, 4}}, true, false});
  std::vector<scenarios::SnapshotInput> pictures;
  pictures.push_back(in);                   // first picture
  pictures.push_back(in);                   // another localizer, the same moment
  pictures.back().particles = {{12.0, 5.0}};
  pictures.back().weights = {1.0};
  pictures.push_back(pictures.back());      // its view negative
  pictures.back().cameras[0].negative = true;
  pictures.push_back(in);                   // the next moment: the true path grew
  pictures.back().true_path.push_back({6.0, 6.0});
  pictures.push_back(pictures.back());      // the camera off
  pictures.back().cameras[0].on = false;
  pictures.push_back(pictures.back());      // no reference pose
  pictures.back().has_truth = false;
  pictures.push_back(in);                   // another map
  pictures.back().map = &other_map;
  pictures.back().geometry = &other_geometry;
  pictures.push_back(pictures.back());      // no furniture
  pictures.back().geometry = nullptr;
  scenarios::SnapshotPainter painter(40.0);
  for (std::size_t i = 0; i < pictures.size(); ++i) {
    const cv::Mat expected = scenarios::draw_snapshot(pictures[i], 40.0);
    const cv::Mat painted = painter.draw(pictures[i]);
    ASSERT_EQ(painted.size(), expected.size()) << "picture " << i;
    EXPECT_EQ(cv::norm(painted, expected, cv::NORM_INF), 0.0) << "picture " << i;
  }
}
