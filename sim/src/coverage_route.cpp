#include "sim/coverage_route.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "sim/path_planner.h"

namespace sim {
namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distance_to_boundary(const cameras::FloorRegion& region, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto* rings : {&region.outer, &region.holes})
    for (const auto& ring : *rings)
      for (std::size_t i = 0; i < ring.size(); ++i)
        d = std::min(d, distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]));
  return d;
}

// The cells (of `map`, inside a window) of the piece being swept.
class Piece {
 public:
  Piece(const cameras::FloorRegion& region, const world::OccupancyGrid& map, const world::DistanceField& field,
        const CoverageParams& params)
      : map_(map) {
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& ring : region.outer)
      for (const auto& p : ring) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (region.empty()) return;
    const world::CellIndex a = map.cell_of(lo), b = map.cell_of(hi);
    col0_ = std::max(a.col, 0), row0_ = std::max(a.row, 0);
    cols_ = std::max(0, std::min(b.col, map.width() - 1) - col0_ + 1);
    rows_ = std::max(0, std::min(b.row, map.height() - 1) - row0_ + 1);
    std::vector<char> in(static_cast<std::size_t>(cols_) * rows_, 0);
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < cols_; ++c) {
        const Eigen::Vector2d p = map.cell_center(col0_ + c, row0_ + r);
        in[r * cols_ + c] = passable(map, field, p, params.clearance) && region.contains(p) &&
                            distance_to_boundary(region, p) >= params.margin;
      }
    label_largest(in);
  }

  bool contains(const Eigen::Vector2d& p) const {
    const world::CellIndex c = map_.cell_of(p);
    const int lc = c.col - col0_, lr = c.row - row0_;
    return lc >= 0 && lr >= 0 && lc < cols_ && lr < rows_ && member_[lr * cols_ + lc];
  }
  const std::vector<Eigen::Vector2d>& centres() const { return centres_; }

 private:
  // Keeps the largest 4-connected piece (the first found, row by row, on a tie).
  void label_largest(const std::vector<char>& in) {
    std::vector<int> label(in.size(), -1);
    std::vector<int> best;
    for (std::size_t seed = 0; seed < in.size(); ++seed) {
      if (!in[seed] || label[seed] >= 0) continue;
      std::vector<int> piece{static_cast<int>(seed)};
      label[seed] = static_cast<int>(seed);
      for (std::size_t k = 0; k < piece.size(); ++k) {
        const int c = piece[k] % cols_, r = piece[k] / cols_;
        const int next[4][2] = {{c + 1, r}, {c - 1, r}, {c, r + 1}, {c, r - 1}};
        for (const auto& n : next) {
          if (n[0] < 0 || n[1] < 0 || n[0] >= cols_ || n[1] >= rows_) continue;
          const int i = n[1] * cols_ + n[0];
          if (in[i] && label[i] < 0) label[i] = static_cast<int>(seed), piece.push_back(i);
        }
      }
      if (piece.size() > best.size()) best = std::move(piece);
    }
    member_.assign(in.size(), 0);
    for (int i : best) {
      member_[i] = 1;
      centres_.push_back(map_.cell_center(col0_ + i % cols_, row0_ + i / cols_));
    }
  }

  const world::OccupancyGrid& map_;
  int col0_ = 0, row0_ = 0, cols_ = 0, rows_ = 0;
  std::vector<char> member_;
  std::vector<Eigen::Vector2d> centres_;
};

// The axis of the largest spread of the cells (closed form of the 2x2 eigenproblem).
Eigen::Vector2d principal_axis(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - mean;
    xx += d.x() * d.x(), xy += d.x() * d.y(), yy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2.0 * xy, xx - yy);
  return {std::cos(angle), std::sin(angle)};
}

// One pass's sweep lines along `along`, in order across them, all running forward.
std::vector<SweepLine> pass_lines(const Piece& piece, const Eigen::Vector2d& along, double offset, int pass,
                                  double resolution, const CoverageParams& params) {
  const Eigen::Vector2d across(-along.y(), along.x());
  double u_lo = INFINITY, u_hi = -INFINITY, v_lo = INFINITY, v_hi = -INFINITY;
  for (const auto& p : piece.centres()) {
    u_lo = std::min(u_lo, p.dot(along)), u_hi = std::max(u_hi, p.dot(along));
    v_lo = std::min(v_lo, p.dot(across)), v_hi = std::max(v_hi, p.dot(across));
  }
  // Lines centred on the piece (then offset); those that miss it are dropped below.
  const int count = 1 + static_cast<int>(std::floor((v_hi - v_lo) / params.spacing + 1e-9));
  const double first = 0.5 * (v_lo + v_hi) - 0.5 * (count - 1) * params.spacing + offset;
  const double step = 0.25 * resolution;
  std::vector<SweepLine> lines;
  for (int k = -1; k <= count; ++k) {
    const double v = first + k * params.spacing;
    // The longest run of consecutive samples inside the piece.
    double best_lo = 0.0, best_hi = -1.0, run_lo = 0.0;
    bool in_run = false;
    for (double u = u_lo - resolution; u <= u_hi + resolution; u += step) {
      const bool inside = piece.contains(u * along + v * across);
      if (inside && !in_run) run_lo = u;
      if (inside && u - run_lo > best_hi - best_lo) best_lo = run_lo, best_hi = u;
      in_run = inside;
    }
    if (best_hi - best_lo < params.min_line_length) continue;
    lines.push_back({best_lo * along + v * across, best_hi * along + v * across, pass});
  }
  return lines;
}

// The pass in boustrophedon order, starting at the line end nearest `from`.
std::vector<SweepLine> boustrophedon(std::vector<SweepLine> lines, const Eigen::Vector2d* from) {
  if (lines.empty()) return lines;
  bool reverse_order = false, first_back = false;
  if (from != nullptr) {
    double best = INFINITY;
    for (int option = 0; option < 4; ++option) {
      const SweepLine& line = option < 2 ? lines.front() : lines.back();
      const double d = ((option % 2 == 0 ? line.start : line.end) - *from).norm();
      if (d < best - 1e-9) best = d, reverse_order = option >= 2, first_back = option % 2 == 1;
    }
  }
  if (reverse_order) std::reverse(lines.begin(), lines.end());
  for (std::size_t i = 0; i < lines.size(); ++i)
    if ((i % 2 == 1) != first_back) std::swap(lines[i].start, lines[i].end);
  return lines;
}

}  // namespace

CoverageRoute coverage_zigzag(const cameras::FloorRegion& region, const world::OccupancyGrid& map,
                              const world::DistanceField& field, const CoverageParams& params) {
  assert(params.spacing > 0.0 && params.passes >= 1 && field.max_distance() >= params.clearance);
  CoverageRoute route;
  const Piece piece(region, map, field, params);
  if (piece.centres().empty()) return route;
  route.principal_direction = principal_axis(piece.centres());
  constexpr int kMaxPasses = 8;
  for (int pass = 0; pass < params.passes || (route.sweep_length < params.min_sweep_length && pass < kMaxPasses);
       ++pass) {
    const Eigen::Vector2d& p = route.principal_direction;
    const Eigen::Vector2d along = pass % 2 == 0 ? p : Eigen::Vector2d(-p.y(), p.x());
    const double offset = (pass / 2) % 2 == 1 ? 0.5 * params.spacing : 0.0;
    const auto lines = pass_lines(piece, along, offset, pass, map.resolution(), params);
    if (lines.empty()) continue;  // the piece is too narrow across this direction
    for (const SweepLine& line : boustrophedon(lines, route.waypoints.empty() ? nullptr : &route.waypoints.back())) {
      if (!route.waypoints.empty() &&
          !segment_clear(map, field, route.waypoints.back(), line.start, params.clearance)) {
        const auto join = plan_path(map, field, route.waypoints.back(), line.start, params.clearance);
        if (!join) continue;
        route.waypoints.insert(route.waypoints.end(), join->begin() + 1, join->end() - 1);
      }
      route.waypoints.push_back(line.start);
      route.waypoints.push_back(line.end);
      route.lines.push_back(line);
      route.sweep_length += (line.end - line.start).norm();
    }
  }
  return route;
}

}  // namespace sim
