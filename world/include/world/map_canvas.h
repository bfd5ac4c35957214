#pragma once
// A bird's-eye picture of a map: the occupancy grid drawn at a chosen scale,
// with helpers to draw poses, points, polygons, covariance ellipses, a legend
// and a scale bar in world coordinates. Used by `dsmcl world` and by the
// belief snapshots.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "world/geometry.h"
#include "world/occupancy_grid.h"
#include "world/pose2.h"

namespace world {

class MapCanvas {
 public:
  // pixels_per_metre > 0; the picture covers the whole grid.
  MapCanvas(const OccupancyGrid& grid, double pixels_per_metre);

  cv::Mat& image() { return image_; }
  const cv::Mat& image() const { return image_; }
  double pixels_per_metre() const { return scale_; }
  cv::Point2f to_pixel(const Eigen::Vector2d& world_point) const;

  // Obstacle outlines filled with their own colours (for worlds with geometry).
  void draw_footprints(const std::vector<Footprint>& footprints);
  void draw_polygon(const std::vector<Eigen::Vector2d>& polygon, const cv::Scalar& bgr, int thickness = 1,
                    bool filled = false, double alpha = 1.0);
  void draw_point(const Eigen::Vector2d& p, const cv::Scalar& bgr, int radius_px = 2);
  // draw_point for the many small dots of a particle cloud: radius 1 to 3
  // px blends cv::circle's own anti-aliased coverage (taken from it once per
  // radius) into the picture, at a small part of its cost per dot (20 000
  // particles were 30 ms an image). The same pixels, each within 2 levels
  // per channel of cv::circle's (it blends some edge pixels twice). Other
  // radii, and dots at the picture's border, are draw_point's.
  void draw_dot(const Eigen::Vector2d& p, const cv::Scalar& bgr, int radius_px);
  // An arrow of `length_m` along the heading.
  void draw_pose(const Pose2& pose, const cv::Scalar& bgr, double length_m = 0.5, int thickness = 2);
  void draw_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& bgr, int thickness = 1);
  void draw_path(const std::vector<Eigen::Vector2d>& path, const cv::Scalar& bgr, int thickness = 1);
  // The `sigma`-sigma ellipse of a 2x2 covariance (m^2) centred at `mean`.
  void draw_covariance(const Eigen::Vector2d& mean, const Eigen::Matrix2d& covariance, const cv::Scalar& bgr,
                       double sigma = 2.0, int thickness = 2);
  // A scale bar in the bottom-left corner with a round length.
  void draw_scale_bar();
  // Coloured entries in the top-right corner on a white panel, `top_px` from the top.
  void draw_legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries, int top_px = 8);
  void draw_text(const std::string& text, cv::Point at, double size = 0.5, const cv::Scalar& bgr = {0, 0, 0});

 private:
  double scale_;
  Eigen::Vector2d origin_, top_right_;
  cv::Mat image_;
};

}  // namespace world
