#include "world/visibility_raster.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace world {

namespace {

// Adds `delta` to the depth of every cell whose centre is inside `ring`
// (even-odd along each row of centres: exact for a simple ring).
void add_ring_depth(const VisibilityRaster::Ring& ring, int delta, double origin_x, double origin_y, double res, int width,
                    int height, std::vector<int>& depth) {
  std::vector<double> crossings;
  for (int row = 0; row < height; ++row) {
    const double y = origin_y + (row + 0.5) * res;
    crossings.clear();
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector2d& a = ring[i];
      const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
      // Half-open in y so a vertex on the row counts once.
      if ((a.y() <= y) == (b.y() <= y)) continue;
      crossings.push_back(a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
      // Centres x = origin + (col + 0.5) res inside [left, right).
      const int first = std::max(0, static_cast<int>(std::ceil((crossings[k] - origin_x) / res - 0.5)));
      const int last = std::min(width, static_cast<int>(std::ceil((crossings[k + 1] - origin_x) / res - 0.5)));
      for (int col = first; col < last; ++col) depth[static_cast<std::size_t>(row) * width + col] += delta;
    }
  }
}

}  // namespace

VisibilityRaster::VisibilityRaster(std::string camera_id, const std::vector<Ring>& outer, const std::vector<Ring>& holes,
                                   const world::OccupancyGrid& map, const VisibilityRasterParams& params,
                                   const std::function<double(const Eigen::Vector2d&)>& rate_factor)
    : camera_id_(std::move(camera_id)), params_(params) {
  if (!(params.detection_rate >= 0.0 && params.detection_rate <= 1.0))
    throw std::invalid_argument("VisibilityRaster '" + camera_id_ + "': detection_rate must be in [0, 1]");
  if (!(params.min_miss_factor > 0.0 && params.min_miss_factor <= 1.0))
    throw std::invalid_argument("VisibilityRaster '" + camera_id_ + "': min_miss_factor must be in (0, 1]");
  if (params.map_cells_per_cell < 1)
    throw std::invalid_argument("VisibilityRaster '" + camera_id_ + "': map_cells_per_cell must be >= 1");
  const double res = map.resolution() * params.map_cells_per_cell;
  inverse_resolution_ = 1.0 / res;
  origin_x_ = map.origin().x();
  origin_y_ = map.origin().y();
  // Bounding box of the outer rings, snapped outwards to the lattice.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = Eigen::Vector2d::Constant(-INFINITY);
  for (const Ring& ring : outer)
    for (const Eigen::Vector2d& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  if (lo.x() > hi.x()) {  // no region: factor 1 everywhere
    detect_.assign(1, 0.0f);
    codes_.assign(1, 0);
    return;
  }
  const double col0 = std::floor((lo.x() - origin_x_) / res), row0 = std::floor((lo.y() - origin_y_) / res);
  origin_x_ += col0 * res;
  origin_y_ += row0 * res;
  width_ = std::max(1, static_cast<int>(std::ceil((hi.x() - origin_x_) / res)));
  height_ = std::max(1, static_cast<int>(std::ceil((hi.y() - origin_y_) / res)));
  std::vector<int> depth(static_cast<std::size_t>(width_) * height_, 0);
  for (const Ring& ring : outer) add_ring_depth(ring, +1, origin_x_, origin_y_, res, width_, height_, depth);
  for (const Ring& ring : holes) add_ring_depth(ring, -1, origin_x_, origin_y_, res, width_, height_, depth);
  detect_.assign(depth.size(), 0.0f);
  std::vector<double> factor(depth.size(), -1.0);  // -1: not in view
  for (int row = 0; row < height_; ++row)
    for (int col = 0; col < width_; ++col) {
      const std::size_t i = static_cast<std::size_t>(row) * width_ + col;
      if (depth[i] <= 0) continue;
      double p = params.detection_rate;
      if (rate_factor) p *= rate_factor({origin_x_ + (col + 0.5) * res, origin_y_ + (row + 0.5) * res});
      p = std::clamp(p, 0.0, 1.0);
      if (p <= 0.0) continue;
      detect_[i] = static_cast<float>(p);
      factor[i] = std::max(1.0 - p, params.min_miss_factor);
      ++cells_in_view_;
    }
  encode(factor);
}

void VisibilityRaster::encode(const std::vector<double>& factor) {
  codes_.assign(factor.size(), 0);
  std::map<double, std::uint8_t> distinct;  // factor -> code, in view only
  for (double f : factor)
    if (f >= 0.0 && distinct.size() <= 255) distinct.emplace(f, 0);
  const bool exact = distinct.size() <= 255;
  std::uint8_t next = 1;
  if (exact)
    for (auto& [f, code] : distinct) {
      code = next++;
      factor_[code] = f;
      log_factor_[code] = std::log(f);
    }
  else
    // Log of the factor in 254 steps from log(min_miss_factor) to 0 (codes
    // 1..255; code 255 is a factor of 1, which is "in view" all the same).
    for (int code = 1; code <= 255; ++code) {
      log_factor_[code] = std::log(params_.min_miss_factor) * (255 - code) / 254.0;
      factor_[code] = std::exp(log_factor_[code]);
    }
  const double log_floor = std::log(params_.min_miss_factor);
  for (std::size_t i = 0; i < factor.size(); ++i) {
    if (factor[i] < 0.0) continue;
    if (exact)
      codes_[i] = distinct.at(factor[i]);
    else
      codes_[i] = static_cast<std::uint8_t>(1 + std::lround(254.0 * (1.0 - std::log(factor[i]) / log_floor)));
  }
}

double VisibilityRaster::detection_probability(const Eigen::Vector2d& p) const {
  const double fc = (p.x() - origin_x_) * inverse_resolution_, fr = (p.y() - origin_y_) * inverse_resolution_;
  if (!(fc >= 0.0 && fr >= 0.0 && fc < width_ && fr < height_)) return 0.0;
  return detect_[static_cast<std::size_t>(fr) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(fc)];
}

}  // namespace world
