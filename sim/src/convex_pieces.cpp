#include "sim/convex_pieces.h"

#include <algorithm>
#include <cassert>

#include "world/geometry.h"

namespace sim {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Inclusive of the boundary, so a vertex on the ear's edge blocks it.
bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

using Piece = std::vector<std::size_t>;  // vertex indices, counter-clockwise

std::vector<Piece> ear_clip(const Polygon2& v) {
  std::vector<std::size_t> ring(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) ring[i] = i;
  std::vector<Piece> triangles;
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const std::size_t a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
      if (cross(v[a], v[b], v[c]) <= 0.0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (std::size_t k : ring)
        if (k != a && k != b && k != c && in_triangle(v[k], v[a], v[b], v[c])) empty = false;
      if (!empty) continue;
      triangles.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    // A simple polygon always has an ear; only collinear runs can stall, and
    // dropping a flat vertex does not change the area.
    if (!clipped) {
      for (std::size_t i = 0; i < n && !clipped; ++i)
        if (cross(v[ring[(i + n - 1) % n]], v[ring[i]], v[ring[(i + 1) % n]]) == 0.0) {
          ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
          clipped = true;
        }
      if (!clipped) break;
    }
  }
  if (ring.size() == 3 && cross(v[ring[0]], v[ring[1]], v[ring[2]]) > 0.0) triangles.push_back(ring);
  return triangles;
}

// The union of two pieces sharing the edge (a, b), or empty when they don't.
Piece merge(const Piece& p, const Piece& q) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t a = p[i], b = p[(i + 1) % p.size()];
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (q[j] != b || q[(j + 1) % q.size()] != a) continue;
      Piece out;
      // p from b round to a, then q from a's successor round to b's predecessor.
      for (std::size_t k = 0; k < p.size(); ++k) out.push_back(p[(i + 1 + k) % p.size()]);
      for (std::size_t k = 2; k < q.size(); ++k) out.push_back(q[(j + k) % q.size()]);
      return out;
    }
  }
  return {};
}

Polygon2 points_of(const Piece& piece, const Polygon2& v) {
  Polygon2 out;
  for (std::size_t k : piece) out.push_back(v[k]);
  return out;
}

}  // namespace

bool is_convex(const Polygon2& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (cross(p[i], p[(i + 1) % p.size()], p[(i + 2) % p.size()]) < -1e-12) return false;
  return p.size() >= 3;
}

std::vector<Polygon2> convex_pieces(const Polygon2& polygon, std::size_t max_vertices) {
  assert(max_vertices >= 3);
  Polygon2 v = polygon;
  if (world::signed_area(v) < 0.0) std::reverse(v.begin(), v.end());
  if (is_convex(v) && v.size() <= max_vertices) return {v};
  std::vector<Piece> pieces = ear_clip(v);
  // Hertel-Mehlhorn: drop a diagonal whenever the two sides stay convex.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < pieces.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < pieces.size() && !merged; ++j) {
        Piece u = merge(pieces[i], pieces[j]);
        if (u.empty() || u.size() > max_vertices || !is_convex(points_of(u, v))) continue;
        pieces[i] = std::move(u);
        pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
  }
  std::vector<Polygon2> out;
  for (const auto& p : pieces) out.push_back(points_of(p, v));
  return out;
}

}  // namespace sim
