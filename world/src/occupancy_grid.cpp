#include "world/occupancy_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>

namespace world {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Eigen::Vector2d origin, std::int8_t fill)
    : width_(width), height_(height), resolution_(resolution), origin_(origin),
      cells_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill) {
  assert(width >= 0 && height >= 0 && resolution > 0.0);
}

CellIndex OccupancyGrid::cell_of(const Eigen::Vector2d& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_))};
}

Eigen::Vector2d OccupancyGrid::cell_center(int col, int row) const {
  return origin_ + Eigen::Vector2d(col + 0.5, row + 0.5) * resolution_;
}

std::int8_t OccupancyGrid::value_at(const Eigen::Vector2d& p) const {
  const CellIndex c = cell_of(p);
  return in_bounds(c.col, c.row) ? at(c.col, c.row) : kUnknown;
}

std::size_t OccupancyGrid::count(std::int8_t value) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), value));
}

namespace {

// Does segment a-b pass through the open box [lo, hi] (shrunk by eps)? Liang-Barsky.
bool segment_crosses_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, Eigen::Vector2d lo, Eigen::Vector2d hi) {
  const double eps = 1e-9;
  lo.array() += eps;
  hi.array() -= eps;
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] <= lo[k] || a[k] >= hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - a[k]) / d[k], tb = (hi[k] - a[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 0.0;
}

void mark_outside_unknown(OccupancyGrid& g) {
  const int w = g.width(), h = g.height();
  std::vector<char> seen(static_cast<std::size_t>(w) * h, 0);
  std::deque<CellIndex> queue;
  auto push = [&](int c, int r) {
    if (!g.in_bounds(c, r) || g.at(c, r) != OccupancyGrid::kFree) return;
    char& s = seen[static_cast<std::size_t>(r) * w + c];
    if (s) return;
    s = 1;
    queue.push_back({c, r});
  };
  for (int c = 0; c < w; ++c) push(c, 0), push(c, h - 1);
  for (int r = 0; r < h; ++r) push(0, r), push(w - 1, r);
  std::size_t reached = 0;
  while (!queue.empty()) {
    const CellIndex q = queue.front();
    queue.pop_front();
    ++reached;
    push(q.col + 1, q.row), push(q.col - 1, q.row), push(q.col, q.row + 1), push(q.col, q.row - 1);
  }
  if (reached == g.count(OccupancyGrid::kFree)) return;  // not enclosed: keep everything free
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      if (seen[static_cast<std::size_t>(r) * w + c]) g.set(c, r, OccupancyGrid::kUnknown);
}

}  // namespace

OccupancyGrid rasterize(const WorldGeometry& world, const RasterizeOptions& o) {
  const Bounds b = world.bounds();
  const double res = o.resolution;
  // Snap the origin to whole cells so that walls on round coordinates fall on cell borders.
  const Eigen::Vector2d origin((std::floor((b.min.x() - o.margin) / res)) * res,
                               (std::floor((b.min.y() - o.margin) / res)) * res);
  const int width = static_cast<int>(std::ceil((b.max.x() + o.margin - origin.x()) / res - 1e-9));
  const int height = static_cast<int>(std::ceil((b.max.y() + o.margin - origin.y()) / res - 1e-9));
  OccupancyGrid g(std::max(width, 1), std::max(height, 1), res, origin, OccupancyGrid::kFree);

  for (const auto& f : world.footprints()) {
    Eigen::Vector2d lo = f.vertices.front(), hi = lo;
    for (const auto& v : f.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const CellIndex c0 = g.cell_of(lo), c1 = g.cell_of(hi);
    for (int r = std::max(c0.row, 0); r <= std::min(c1.row, g.height() - 1); ++r)
      for (int c = std::max(c0.col, 0); c <= std::min(c1.col, g.width() - 1); ++c) {
        if (g.at(c, r) == OccupancyGrid::kOccupied) continue;
        bool hit = point_in_polygon(g.cell_center(c, r), f.vertices);
        const Eigen::Vector2d cell_lo = origin + Eigen::Vector2d(c, r) * res;
        for (std::size_t i = 0; !hit && i < f.vertices.size(); ++i)
          hit = segment_crosses_box(f.vertices[i], f.vertices[(i + 1) % f.vertices.size()], cell_lo,
                                    cell_lo + Eigen::Vector2d(res, res));
        if (hit) g.set(c, r, OccupancyGrid::kOccupied);
      }
  }
  if (o.outside_unknown) mark_outside_unknown(g);
  return g;
}

WorldGeometry geometry_from_grid(const OccupancyGrid& g, double height) {
  struct Run {
    int c0, c1, r0, r1;  // inclusive cell range
  };
  std::vector<Run> open, done;
  for (int r = 0; r < g.height(); ++r) {
    std::vector<Run> row;
    for (int c = 0; c < g.width();) {
      if (g.at(c, r) != OccupancyGrid::kOccupied) {
        ++c;
        continue;
      }
      int e = c;
      while (e + 1 < g.width() && g.at(e + 1, r) == OccupancyGrid::kOccupied) ++e;
      row.push_back({c, e, r, r});
      c = e + 1;
    }
    // Extend a run from the row below when it has the same extent.
    std::vector<Run> next;
    std::size_t k = 0;
    for (auto& run : row) {
      while (k < open.size() && open[k].c0 < run.c0) done.push_back(open[k++]);
      if (k < open.size() && open[k].c0 == run.c0 && open[k].c1 == run.c1) {
        run.r0 = open[k++].r0;
      }
      next.push_back(run);
    }
    while (k < open.size()) done.push_back(open[k++]);
    open = std::move(next);
  }
  done.insert(done.end(), open.begin(), open.end());
  WorldGeometry w;
  w.name = "map";
  const double res = g.resolution();
  for (const auto& run : done) {
    const Eigen::Vector2d lo = g.origin() + Eigen::Vector2d(run.c0, run.r0) * res;
    const Eigen::Vector2d hi = g.origin() + Eigen::Vector2d(run.c1 + 1, run.r1 + 1) * res;
    w.boxes.push_back({0.5 * (lo + hi), hi - lo, 0.0, height, {225, 222, 215}});
  }
  return w;
}

}  // namespace world
