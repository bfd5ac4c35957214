#include "world/map_canvas.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace world {

MapCanvas::MapCanvas(const OccupancyGrid& grid, double ppm)
    : scale_(ppm), origin_(grid.min_corner()), top_right_(grid.max_corner()) {
  const int w = std::max(1, static_cast<int>(std::lround(grid.width() * grid.resolution() * ppm)));
  const int h = std::max(1, static_cast<int>(std::lround(grid.height() * grid.resolution() * ppm)));
  cv::Mat cells(grid.height(), grid.width(), CV_8UC3);
  for (int r = 0; r < grid.height(); ++r)
    for (int c = 0; c < grid.width(); ++c) {
      const std::int8_t v = grid.at(c, grid.height() - 1 - r);
      const unsigned char g = v == OccupancyGrid::kOccupied ? 40 : (v == OccupancyGrid::kFree ? 255 : 200);
      cells.at<cv::Vec3b>(r, c) = {g, g, g};
    }
  // Shrinking averages cells (thin walls stay visible); enlarging keeps them crisp.
  const bool shrinking = ppm * grid.resolution() < 1.0;
  cv::resize(cells, image_, {w, h}, 0, 0, shrinking ? cv::INTER_AREA : cv::INTER_NEAREST);
}

cv::Point2f MapCanvas::to_pixel(const Eigen::Vector2d& p) const {
  return {static_cast<float>((p.x() - origin_.x()) * scale_), static_cast<float>((top_right_.y() - p.y()) * scale_)};
}

namespace {
std::vector<cv::Point> pixels(const MapCanvas& c, const std::vector<Eigen::Vector2d>& poly) {
  std::vector<cv::Point> out;
  for (const auto& v : poly) out.push_back(c.to_pixel(v));
  return out;
}
}  // namespace

void MapCanvas::draw_footprints(const std::vector<Footprint>& footprints) {
  for (const auto& f : footprints) {
    const std::vector<cv::Point> px = pixels(*this, f.vertices);
    cv::fillPoly(image_, std::vector<std::vector<cv::Point>>{px}, cv::Scalar(f.color.b, f.color.g, f.color.r) * 0.7,
                 cv::LINE_AA);
    cv::polylines(image_, px, true, {30, 30, 30}, 1, cv::LINE_AA);
  }
}

void MapCanvas::draw_polygon(const std::vector<Eigen::Vector2d>& poly, const cv::Scalar& bgr, int thickness,
                             bool filled, double alpha) {
  if (poly.size() < 2) return;
  const std::vector<cv::Point> px = pixels(*this, poly);
  if (filled) {
    cv::Mat overlay = image_.clone();
    cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{px}, bgr, cv::LINE_AA);
    cv::addWeighted(overlay, alpha, image_, 1.0 - alpha, 0.0, image_);
  }
  if (thickness > 0) cv::polylines(image_, px, true, bgr, thickness, cv::LINE_AA);
}

void MapCanvas::draw_point(const Eigen::Vector2d& p, const cv::Scalar& bgr, int radius_px) {
  cv::circle(image_, to_pixel(p), radius_px, bgr, cv::FILLED, cv::LINE_AA);
}

namespace {
constexpr int kMaxDotRadius = 3;

// cv::circle's filled anti-aliased dot of radius r at the centre of a
// square patch: each pixel's coverage, 255 where fully covered.
cv::Mat dot_coverage_of(int r) {
  const int half = r + 2;
  cv::Mat patch = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_8UC1);
  cv::circle(patch, {half, half}, r, cv::Scalar(255), cv::FILLED, cv::LINE_AA);
  return patch;
}

const cv::Mat& dot_coverage(int r) {
  static const cv::Mat patches[kMaxDotRadius + 1] = {cv::Mat(), dot_coverage_of(1), dot_coverage_of(2),
                                                     dot_coverage_of(3)};
  return patches[r];
}
}  // namespace

void MapCanvas::draw_dot(const Eigen::Vector2d& p, const cv::Scalar& bgr, int radius_px) {
  if (radius_px < 1 || radius_px > kMaxDotRadius || image_.type() != CV_8UC3) {
    draw_point(p, bgr, radius_px);
    return;
  }
  const cv::Point centre = to_pixel(p);  // rounded, as cv::circle's argument is
  const cv::Mat& coverage = dot_coverage(radius_px);
  const int half = coverage.rows / 2;
  // cv::circle clips its anti-aliased edge at the picture's border its own way.
  if (centre.x < half || centre.y < half || centre.x + half >= image_.cols || centre.y + half >= image_.rows) {
    draw_point(p, bgr, radius_px);
    return;
  }
  const int colour[3] = {cv::saturate_cast<uchar>(bgr[0]), cv::saturate_cast<uchar>(bgr[1]),
                         cv::saturate_cast<uchar>(bgr[2])};
  for (int dy = 0; dy < coverage.rows; ++dy) {
    const int y = centre.y - half + dy;
    const uchar* a = coverage.ptr<uchar>(dy);
    cv::Vec3b* row = image_.ptr<cv::Vec3b>(y);
    for (int dx = 0; dx < coverage.cols; ++dx) {
      const int x = centre.x - half + dx;
      if (a[dx] == 0) continue;
      // background + (colour - background) x coverage / 255, rounded.
      for (int ch = 0; ch < 3; ++ch) {
        const int v = row[x][ch];
        row[x][ch] = static_cast<uchar>((v * 255 + (colour[ch] - v) * a[dx] + 127) / 255);
      }
    }
  }
}

void MapCanvas::draw_pose(const Pose2& pose, const cv::Scalar& bgr, double length_m, int thickness) {
  const Eigen::Vector2d tip = pose.transform_point({length_m, 0.0});
  cv::circle(image_, to_pixel(pose.translation()), std::max(3, static_cast<int>(0.12 * scale_)), bgr, thickness,
             cv::LINE_AA);
  cv::arrowedLine(image_, to_pixel(pose.translation()), to_pixel(tip), bgr, thickness, cv::LINE_AA, 0, 0.3);
}

void MapCanvas::draw_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const cv::Scalar& bgr, int thickness) {
  cv::line(image_, to_pixel(a), to_pixel(b), bgr, thickness, cv::LINE_AA);
}

void MapCanvas::draw_path(const std::vector<Eigen::Vector2d>& path, const cv::Scalar& bgr, int thickness) {
  if (path.size() < 2) return;
  cv::polylines(image_, pixels(*this, path), false, bgr, thickness, cv::LINE_AA);
}

void MapCanvas::draw_covariance(const Eigen::Vector2d& mean, const Eigen::Matrix2d& cov, const cv::Scalar& bgr,
                                double sigma, int thickness) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(0.5 * (cov + cov.transpose()));
  const Eigen::Vector2d ev = es.eigenvalues().cwiseMax(0.0);
  const Eigen::Vector2d major = es.eigenvectors().col(1);
  // Image y points down: the angle flips sign.
  const double angle_deg = -std::atan2(major.y(), major.x()) * 180.0 / M_PI;
  const cv::Size2f axes(static_cast<float>(std::max(1.0, sigma * std::sqrt(ev(1)) * scale_)),
                        static_cast<float>(std::max(1.0, sigma * std::sqrt(ev(0)) * scale_)));
  cv::ellipse(image_, cv::RotatedRect(to_pixel(mean), axes * 2.0f, static_cast<float>(angle_deg)), bgr, thickness,
              cv::LINE_AA);
}

void MapCanvas::draw_scale_bar() {
  // The largest of 1-2-5 x 10^k metres that fits in a fifth of the width.
  const double max_m = 0.2 * image_.cols / scale_;
  double len = std::pow(10.0, std::floor(std::log10(std::max(max_m, 1e-3))));
  for (double m : {5.0, 2.0, 1.0})
    if (len * m <= max_m) {
      len *= m;
      break;
    }
  const int px = static_cast<int>(std::lround(len * scale_));
  const cv::Point a(12, image_.rows - 14), b(12 + px, image_.rows - 14);
  cv::rectangle(image_, a + cv::Point(-6, -22), b + cv::Point(6, 8), {255, 255, 255}, cv::FILLED);
  cv::line(image_, a, b, {0, 0, 0}, 3);
  cv::line(image_, a + cv::Point(0, -5), a + cv::Point(0, 5), {0, 0, 0}, 2);
  cv::line(image_, b + cv::Point(0, -5), b + cv::Point(0, 5), {0, 0, 0}, 2);
  char text[32];
  std::snprintf(text, sizeof text, len >= 1.0 ? "%.0f m" : "%.1f m", len);
  cv::putText(image_, text, a + cv::Point(0, -8), cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
}

void MapCanvas::draw_legend(const std::vector<std::pair<std::string, cv::Scalar>>& entries, int top_px) {
  if (entries.empty()) return;
  int width = 0;
  for (const auto& e : entries) {
    int base = 0;
    width = std::max(width, cv::getTextSize(e.first, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &base).width);
  }
  const int row = 18, w = width + 36, h = row * static_cast<int>(entries.size()) + 8;
  const cv::Point tl(image_.cols - w - 8, top_px);
  cv::rectangle(image_, tl, tl + cv::Point(w, h), {255, 255, 255}, cv::FILLED);
  cv::rectangle(image_, tl, tl + cv::Point(w, h), {80, 80, 80}, 1);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const cv::Point c = tl + cv::Point(14, 14 + row * static_cast<int>(i));
    cv::circle(image_, c, 5, entries[i].second, cv::FILLED, cv::LINE_AA);
    cv::putText(image_, entries[i].first, c + cv::Point(12, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1,
                cv::LINE_AA);
  }
}

void MapCanvas::draw_text(const std::string& text, cv::Point at, double size, const cv::Scalar& bgr) {
  cv::putText(image_, text, at, cv::FONT_HERSHEY_SIMPLEX, size, bgr, 1, cv::LINE_AA);
}

}  // namespace world
