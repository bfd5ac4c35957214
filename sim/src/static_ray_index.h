#pragma once
// Ray casts against the static pieces through a uniform grid, walked cell by
// cell along the ray, instead of Box2D's dynamic tree (private to sim/: this
// header includes Box2D). Each candidate is tested with Box2D's own
// b2Shape::RayCast, so the float arithmetic is the tree query's; only the
// way the candidates are found differs. Why that gives the same answer bit
// for bit: see StaticRayIndex::cast in the .cpp.

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sim {

// Box2D's closest-hit query as a fold: each fixture is tested with the best
// fraction so far as maxFraction and a hit replaces it, exactly what
// b2World::RayCast does with a callback that returns the fraction.
struct ClosestHitFold {
  b2RayCastInput input;  // p1, p2 fixed; maxFraction: the best hit so far (1 before any)
  bool hit = false;

  void test(const b2Shape& shape, const b2Transform& transform) {
    b2RayCastOutput output;
    if (shape.RayCast(&output, input, transform, 0)) {
      hit = true;
      input.maxFraction = output.fraction;
    }
  }
  // A hit at fraction 0 ends the tree query; nothing can come before it.
  bool done() const { return hit && input.maxFraction == 0.0f; }
};

// Metres by which the boxes a ray is tested against are grown around what
// they bound: three orders of magnitude above the float error of a hit
// point (a few float ulps of the coordinates: about 1e-5 m on a 100 m
// floor, 1e-4 m on a kilometre), so a ray that misses the box could not
// have hit. 10 cm (Box2D's b2_aabbExtension) was a few percent slower.
constexpr double kRayBoxMargin = 0.02;

struct Box {
  double min_x, min_y, max_x, max_y;
};

// The ray as Box2D sees it, p1 + t (p2 - p1), in doubles: t in [0, 1] is
// Box2D's fraction.
struct RaySegment {
  double px, py, dx, dy;
  double inv_dx, inv_dy;  // 1 / dx, or +-1e300 for 0: the products below keep their signs

  explicit RaySegment(const b2RayCastInput& in)
      : px(in.p1.x), py(in.p1.y), dx(static_cast<double>(in.p2.x) - px), dy(static_cast<double>(in.p2.y) - py),
        inv_dx(reciprocal(dx)), inv_dy(reciprocal(dy)) {}

  // Narrows [t_in, t_out] to the stretch within the box (a slab test; along
  // a side counts as within, so it can only err towards testing a piece).
  bool clip(const Box& b, double& t_in, double& t_out) const {
    const double ax = (b.min_x - px) * inv_dx, bx = (b.max_x - px) * inv_dx;
    const double ay = (b.min_y - py) * inv_dy, by = (b.max_y - py) * inv_dy;
    t_in = std::max(std::max(std::min(ax, bx), std::min(ay, by)), t_in);
    t_out = std::min(std::min(std::max(ax, bx), std::max(ay, by)), t_out);
    return t_in <= t_out;
  }
  // Whether the stretch t in [0, t_max] meets the box.
  bool meets(const Box& b, double t_max) const {
    double t_in = 0.0;
    return clip(b, t_in, t_max);
  }

 private:
  static double reciprocal(double d) { return d == 0.0 ? std::copysign(1e300, d) : 1.0 / d; }
};

class StaticRayIndex {
 public:
  // Indexes every fixture of `body` (the static walls; one child each).
  explicit StaticRayIndex(const b2Body& body);

  // Tests, in `fold`, every piece whose hit could decide the closest one;
  // `ray` is fold.input's segment. Not for concurrent use (tested_by_).
  void cast(const RaySegment& ray, ClosestHitFold& fold) const;

  std::size_t piece_count() const { return pieces_.size(); }

 private:
  struct Piece {
    const b2Shape* shape;
    Box box;  // its AABB grown by kRayBoxMargin
  };
  void test_cell(int cell, const RaySegment& ray, ClosestHitFold& fold) const;
  int column(double x) const;  // of the cell holding x, clamped to the grid
  int row(double y) const;

  std::vector<Piece> pieces_;
  b2Transform transform_;  // the static body's (all pieces share it)
  Box grid_{0.0, 0.0, 0.0, 0.0};  // all pieces' cell boxes lie in it
  double cell_size_ = 1.0, inv_cell_size_ = 1.0;
  int columns_ = 0, rows_ = 0;
  // Cell c's pieces: cell_pieces_[cell_start_[c] .. cell_start_[c + 1]).
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_pieces_;
  // A piece spanning several cells is tested once per ray: the ray that last tested it.
  mutable std::vector<std::uint32_t> tested_by_;
  mutable std::uint32_t ray_stamp_ = 0;
};

}  // namespace sim
