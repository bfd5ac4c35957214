#include "static_ray_index.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace sim {
namespace {

// A piece is listed in every cell its grown box (kRayBoxMargin) overlaps,
// and tested only when the ray passes through that box. Cell size, metres:
// on the office (rooms of 3-5 m) and the paper's office, 2 m cells
// beat 1 m (more steps) and 4 m (more box tests), by 5-15%; one cell for the
// whole floor, i.e. a flat list with a box test, was half as fast
// (sim_bench BM_OfficeScanRayCast, BM_PaperOfficeScanRayCast).
constexpr double kCellSize = 2.0;
constexpr int kMaxCellsPerSide = 1024;  // larger floors get larger cells

}  // namespace

StaticRayIndex::StaticRayIndex(const b2Body& body) : transform_(body.GetTransform()) {
  for (const b2Fixture* f = body.GetFixtureList(); f != nullptr; f = f->GetNext()) {
    assert(f->GetShape()->GetChildCount() == 1);
    b2AABB b;
    f->GetShape()->ComputeAABB(&b, transform_, 0);
    pieces_.push_back({f->GetShape(), {b.lowerBound.x - kRayBoxMargin, b.lowerBound.y - kRayBoxMargin,
                                       b.upperBound.x + kRayBoxMargin, b.upperBound.y + kRayBoxMargin}});
  }
  tested_by_.assign(pieces_.size(), 0);
  if (pieces_.empty()) return;  // no cells: cast tests nothing

  grid_ = pieces_.front().box;
  for (const Piece& p : pieces_) {
    grid_.min_x = std::min(grid_.min_x, p.box.min_x), grid_.min_y = std::min(grid_.min_y, p.box.min_y);
    grid_.max_x = std::max(grid_.max_x, p.box.max_x), grid_.max_y = std::max(grid_.max_y, p.box.max_y);
  }
  const double width = grid_.max_x - grid_.min_x, height = grid_.max_y - grid_.min_y;
  cell_size_ = std::max(kCellSize, std::max(width, height) / kMaxCellsPerSide);
  inv_cell_size_ = 1.0 / cell_size_;
  columns_ = std::max(1, static_cast<int>(std::ceil(width / cell_size_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / cell_size_)));
  grid_.max_x = grid_.min_x + columns_ * cell_size_, grid_.max_y = grid_.min_y + rows_ * cell_size_;

  auto for_each_cell = [&](const Box& b, auto&& visit) {
    for (int y = row(b.min_y); y <= row(b.max_y); ++y)
      for (int x = column(b.min_x); x <= column(b.max_x); ++x) visit(y * columns_ + x);
  };
  // Compressed rows: count per cell, prefix sums, then fill.
  cell_start_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (const Piece& p : pieces_) for_each_cell(p.box, [&](int c) { ++cell_start_[c + 1]; });
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_pieces_.resize(cell_start_.back());
  std::vector<std::uint32_t> filled(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < pieces_.size(); ++i)
    for_each_cell(pieces_[i].box, [&](int c) { cell_pieces_[filled[c]++] = i; });
}

int StaticRayIndex::column(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - grid_.min_x) * inv_cell_size_)), 0, columns_ - 1);
}
int StaticRayIndex::row(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - grid_.min_y) * inv_cell_size_)), 0, rows_ - 1);
}

void StaticRayIndex::test_cell(int cell, const RaySegment& ray, ClosestHitFold& fold) const {
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1] && !fold.done(); ++k) {
    const std::uint32_t index = cell_pieces_[k];
    if (tested_by_[index] == ray_stamp_) continue;
    tested_by_[index] = ray_stamp_;
    const Piece& p = pieces_[index];
    if (ray.meets(p.box, fold.input.maxFraction)) fold.test(*p.shape, transform_);
  }
}

// Why this finds what the tree finds, bit for bit. The tree query is the same
// fold over the pieces in its own order (it prunes only pieces whose fat
// AABB the ray misses, which could not have hit). The fold's result does not
// depend on the order: a piece's fraction does not depend on maxFraction
// (b2PolygonShape::RayCast's `lower`, b2CircleShape's a / rr), and a piece
// hits at maxFraction m exactly when its fraction is <= m, so every order
// ends at the smallest fraction. The one gap is float rounding in that "exactly
// when": a circle compares a <= m * rr, not a / rr <= m, and a polygon
// clips at its exit faces with products too. It matters only when a piece's
// fraction is within an ulp or so of the best so far from another piece, a
// tie of two surfaces at one point (physics.h). So it suffices to test every
// piece that could hit with a fraction <= the final best.
//
// The grid walk tests the pieces of each cell the ray crosses, in order, and
// stops after a cell the best hit lies in or before. A piece it never tested
// has its grown box in no cell crossed so far; a hit on it would lie within
// float error (far below the margin) of the piece, so farther along the ray
// than the end of the last cell crossed by more than the float error of any
// fraction: farther than the best, so it would have been rejected anyway.
// Likewise a piece skipped because the ray's stretch up to the best misses
// its grown box. Outside the grid's box no piece hits, so the walk starts
// where the ray enters it and ends where it leaves.
void StaticRayIndex::cast(const RaySegment& ray, ClosestHitFold& fold) const {
  if (pieces_.empty()) return;
  if (++ray_stamp_ == 0) {  // wrapped after 2^32 rays: forget the old stamps
    std::fill(tested_by_.begin(), tested_by_.end(), 0);
    ray_stamp_ = 1;
  }
  double t_in = 0.0, t_out = 1.0;
  if (!ray.clip(grid_, t_in, t_out)) return;

  // Amanatides and Woo's walk: next_x is the t at which the ray leaves the
  // current column, delta_x the t it takes to cross one.
  int x = column(ray.px + t_in * ray.dx), y = row(ray.py + t_in * ray.dy);
  const double inf = std::numeric_limits<double>::infinity();
  const int step_x = ray.dx > 0.0 ? 1 : -1, step_y = ray.dy > 0.0 ? 1 : -1;
  const double delta_x = ray.dx == 0.0 ? inf : cell_size_ * std::abs(ray.inv_dx);
  const double delta_y = ray.dy == 0.0 ? inf : cell_size_ * std::abs(ray.inv_dy);
  double next_x = ray.dx == 0.0 ? inf : (grid_.min_x + (x + (ray.dx > 0.0)) * cell_size_ - ray.px) * ray.inv_dx;
  double next_y = ray.dy == 0.0 ? inf : (grid_.min_y + (y + (ray.dy > 0.0)) * cell_size_ - ray.py) * ray.inv_dy;
  for (;;) {
    test_cell(y * columns_ + x, ray, fold);
    if (fold.done()) return;
    const double cell_end = std::min(next_x, next_y);
    // Before any hit maxFraction is 1 >= t_out: the second test ends the walk.
    if (fold.input.maxFraction <= cell_end || cell_end >= t_out) return;
    if (next_x < next_y) {
      x += step_x, next_x += delta_x;
      if (x < 0 || x >= columns_) return;
    } else {
      y += step_y, next_y += delta_y;
      if (y < 0 || y >= rows_) return;
    }
  }
}

}  // namespace sim
