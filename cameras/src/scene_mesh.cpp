#include "scene_mesh.h"

#include <cassert>
#include <cmath>

namespace cameras::mesh {
namespace {

Vertex vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const world::Color& c) {
  return {{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
          {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
          {c.r, c.g, c.b, 255}};
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool inside_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

}  // namespace

std::vector<int> triangulate(const std::vector<Eigen::Vector2d>& poly) {
  std::vector<int> remaining(poly.size()), triangles;
  for (std::size_t i = 0; i < poly.size(); ++i) remaining[i] = static_cast<int>(i);
  // Ear clipping: O(n^3) worst case, fine for furniture outlines of a few vertices.
  while (remaining.size() > 3) {
    const std::size_t n = remaining.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int ia = remaining[(i + n - 1) % n], ib = remaining[i], ic = remaining[(i + 1) % n];
      if (cross(poly[ia], poly[ib], poly[ic]) <= 0.0) continue;  // reflex or degenerate corner
      bool ear = true;
      for (int j : remaining)
        if (j != ia && j != ib && j != ic && inside_triangle(poly[j], poly[ia], poly[ib], poly[ic])) ear = false;
      if (!ear) continue;
      triangles.insert(triangles.end(), {ia, ib, ic});
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) break;  // numerically degenerate rest: leave it out rather than loop
  }
  if (remaining.size() == 3) triangles.insert(triangles.end(), {remaining[0], remaining[1], remaining[2]});
  return triangles;
}

void append_cap(Mesh& mesh, const std::vector<Eigen::Vector2d>& outline, double z, const world::Color& color) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (int i : triangulate(outline)) mesh.push_back(vertex({outline[i].x(), outline[i].y(), z}, up, color));
}

void append_prism(Mesh& mesh, const std::vector<Eigen::Vector2d>& outline, double z0, double z1,
                  const world::Color& color) {
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = outline[i];
    const Eigen::Vector2d& q = outline[(i + 1) % n];
    const Eigen::Vector2d d = q - p;
    if (d.norm() < 1e-12) continue;
    const Eigen::Vector3d normal = Eigen::Vector3d(d.y(), -d.x(), 0.0).normalized();  // outward for CCW
    const Eigen::Vector3d p0(p.x(), p.y(), z0), q0(q.x(), q.y(), z0), q1(q.x(), q.y(), z1), p1(p.x(), p.y(), z1);
    for (const Eigen::Vector3d* v : {&p0, &q0, &q1, &p0, &q1, &p1}) mesh.push_back(vertex(*v, normal, color));
  }
  append_cap(mesh, outline, z1, color);
}

std::vector<Eigen::Vector2d> circle(double radius, int segments) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    points.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return points;
}

Mesh world_mesh(const world::WorldGeometry& world) {
  Mesh mesh;
  const world::Bounds b = world.bounds();
  const double margin = 50.0;  // metres: the floor reaches the horizon in any sensible view
  append_cap(mesh,
             {{b.min.x() - margin, b.min.y() - margin},
              {b.max.x() + margin, b.min.y() - margin},
              {b.max.x() + margin, b.max.y() + margin},
              {b.min.x() - margin, b.max.y() + margin}},
             0.0, world.floor_color);
  for (const world::Footprint& f : world.footprints()) {
    if (f.vertices.size() < 3 || f.height <= 0.0) continue;
    std::vector<Eigen::Vector2d> outline = f.vertices;
    if (world::signed_area(outline) < 0.0) outline.assign(f.vertices.rbegin(), f.vertices.rend());
    append_prism(mesh, outline, 0.0, f.height, f.color);
  }
  return mesh;
}

Mesh robot_body_mesh(const RobotAppearance& robot) {
  Mesh mesh;
  append_prism(mesh, circle(robot.footprint_radius, 40), 0.0, robot.body_height, robot.body_color);
  return mesh;
}

Mesh marker_half_mesh(const RobotAppearance& robot, bool front) {
  const MarkerStyle& m = robot.marker;
  const double sign = front ? 1.0 : -1.0;
  std::vector<Eigen::Vector2d> outline;
  if (m.shape == MarkerStyle::Shape::disc) {
    // A half disc from -90 to +90 degrees (front) or +90 to 270 (back).
    const int segments = 24;
    for (int i = 0; i <= segments; ++i) {
      const double a = -0.5 * M_PI + M_PI * i / segments + (front ? 0.0 : M_PI);
      outline.emplace_back(m.radius * std::cos(a), m.radius * std::sin(a));
    }
  } else {
    outline = {{0.0, -sign * m.radius}, {sign * m.radius, -sign * m.radius}, {sign * m.radius, sign * m.radius},
               {0.0, sign * m.radius}};
  }
  Mesh mesh;
  append_cap(mesh, outline, robot.marker_height(), front ? m.front_color : m.back_color);
  return mesh;
}

Mesh unit_cylinder_mesh(const world::Color& color) {
  Mesh mesh;
  append_prism(mesh, circle(1.0, 32), 0.0, 1.0, color);
  return mesh;
}

Mesh unit_box_mesh(const world::Color& color) {
  Mesh mesh;
  append_prism(mesh, {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}, 0.0, 1.0, color);
  return mesh;
}

}  // namespace cameras::mesh
