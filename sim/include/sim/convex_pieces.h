#pragma once
// Splits a simple polygon into convex pieces of at most `max_vertices`
// vertices (Box2D 2.4 polygons are convex with <= b2_maxPolygonVertices = 8):
// ear-clipping triangulation, then Hertel-Mehlhorn merging of neighbouring
// pieces while the union stays convex and small enough. Pure geometry, so it
// is tested without Box2D.

#include <Eigen/Core>
#include <vector>

namespace sim {

using Polygon2 = std::vector<Eigen::Vector2d>;

// `polygon`: simple (world::is_simple_polygon), either orientation. Pieces
// come back counter-clockwise; their areas sum to the polygon's area. A
// convex polygon with <= max_vertices vertices comes back whole.
std::vector<Polygon2> convex_pieces(const Polygon2& polygon, std::size_t max_vertices = 8);

bool is_convex(const Polygon2& polygon);  // counter-clockwise, no reflex vertex

}  // namespace sim
