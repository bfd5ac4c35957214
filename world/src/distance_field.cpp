#include "world/distance_field.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace world {

DistanceField::DistanceField(const OccupancyGrid& grid, double max_distance)
    : width_(grid.width()), height_(grid.height()), resolution_(grid.resolution()), origin_(grid.origin()),
      max_distance_(max_distance), data_(static_cast<std::size_t>(width_) * height_, static_cast<float>(max_distance)) {
  if (width_ == 0 || height_ == 0 || grid.count(OccupancyGrid::kOccupied) == 0) return;
  // distanceTransform measures to the nearest zero pixel: occupied cells are 0.
  cv::Mat free(height_, width_, CV_8UC1);
  for (int r = 0; r < height_; ++r)
    for (int c = 0; c < width_; ++c) free.at<unsigned char>(r, c) = grid.at(c, r) == OccupancyGrid::kOccupied ? 0 : 255;
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  for (int r = 0; r < height_; ++r) {
    const float* d = dist.ptr<float>(r);
    for (int c = 0; c < width_; ++c)
      data_[static_cast<std::size_t>(r) * width_ + c] =
          std::min(static_cast<float>(d[c] * resolution_), static_cast<float>(max_distance));
  }
}

}  // namespace world
