#include "world/geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "world/atomic_file.h"
#include "world/yaml_reader.h"

namespace world {
namespace {

std::vector<Eigen::Vector2d> ccw(std::vector<Eigen::Vector2d> v) {
  if (signed_area(v) < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

Color parse_color(const YamlNode& n) {
  if (!n.is_sequence() || n.size() != 3) n.fail("expected a colour [r, g, b] with each 0..255");
  Color c;
  std::uint8_t* ch[3] = {&c.r, &c.g, &c.b};
  for (std::size_t i = 0; i < 3; ++i) {
    const YamlNode e = n.at(i);
    const int v = e.as_int();
    if (v < 0 || v > 255) e.fail("expected a colour channel 0..255, got " + std::to_string(v));
    *ch[i] = static_cast<std::uint8_t>(v);
  }
  return c;
}

Wall parse_wall(const YamlNode& n) {
  n.allow_only({"from", "to", "thickness", "height", "color"});
  Wall w;
  w.start = n["from"].as_vec2();
  w.end = n["to"].as_vec2();
  if ((w.end - w.start).norm() < 1e-6) n["to"].fail("expected a wall end different from its start");
  if (auto t = n.child("thickness")) w.thickness = positive(*t);
  if (auto h = n.child("height")) w.height = positive(*h);
  if (auto c = n.child("color")) w.color = parse_color(*c);
  return w;
}

Box parse_box(const YamlNode& n) {
  n.allow_only({"center", "size", "yaw", "height", "color"});
  Box b;
  b.center = n["center"].as_vec2();
  const YamlNode size = n["size"];
  b.size = size.as_vec2();
  if (!(b.size.x() > 0 && b.size.y() > 0)) size.fail("expected a size [width, depth] with both > 0");
  b.yaw = n.get_double("yaw", 0.0);
  if (auto h = n.child("height")) b.height = positive(*h);
  if (auto c = n.child("color")) b.color = parse_color(*c);
  return b;
}

PolygonObstacle parse_polygon(const YamlNode& n) {
  n.allow_only({"vertices", "height", "color"});
  PolygonObstacle p;
  const YamlNode v = n["vertices"];
  for (const auto& e : v.elements()) p.vertices.push_back(e.as_vec2());
  if (!is_simple_polygon(p.vertices))
    v.fail("expected a simple polygon: at least 3 vertices, non-zero area, no crossing edges");
  if (auto h = n.child("height")) p.height = positive(*h);
  if (auto c = n.child("color")) p.color = parse_color(*c);
  return p;
}

std::string vec(const Eigen::Vector2d& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[" << v.x() << ", " << v.y() << "]";
  return os.str();
}

std::string col(const Color& c) {
  return "[" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + "]";
}

}  // namespace

double signed_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

bool point_in_polygon(const Eigen::Vector2d& q, const std::vector<Eigen::Vector2d>& p) {
  bool inside = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
        q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x())
      inside = !inside;
  }
  return inside;
}

bool is_simple_polygon(const std::vector<Eigen::Vector2d>& p) {
  const std::size_t n = p.size();
  if (n < 3 || std::abs(signed_area(p)) < 1e-9) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if ((p[i] - p[(i + 1) % n]).norm() < 1e-9) return false;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

std::vector<Footprint> WorldGeometry::footprints() const {
  std::vector<Footprint> out;
  for (const auto& w : walls) {
    const Eigen::Vector2d d = (w.end - w.start).normalized();
    const Eigen::Vector2d n(-d.y(), d.x());
    const double h = 0.5 * w.thickness;
    // Extended by half the thickness at both ends so corners close.
    const Eigen::Vector2d a = w.start - d * h, b = w.end + d * h;
    out.push_back({ccw({a - n * h, b - n * h, b + n * h, a + n * h}), w.height, w.color});
  }
  for (const auto& b : boxes) {
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    const Eigen::Vector2d ax(c, s), ay(-s, c);
    const Eigen::Vector2d hx = ax * 0.5 * b.size.x(), hy = ay * 0.5 * b.size.y();
    out.push_back({ccw({b.center - hx - hy, b.center + hx - hy, b.center + hx + hy, b.center - hx + hy}), b.height,
                   b.color});
  }
  for (const auto& p : polygons) out.push_back({ccw(p.vertices), p.height, p.color});
  return out;
}

Bounds WorldGeometry::bounds() const {
  Bounds b;
  bool first = true;
  for (const auto& f : footprints())
    for (const auto& v : f.vertices) {
      if (first) {
        b.min = b.max = v;
        first = false;
      }
      b.min = b.min.cwiseMin(v);
      b.max = b.max.cwiseMax(v);
    }
  return b;
}

WorldGeometry parse_world(const YamlNode& root) {
  root.expect_map();
  root.allow_only({"name", "floor_color", "walls", "boxes", "polygons"});
  WorldGeometry w;
  w.name = root.get_string("name", "");
  if (auto c = root.child("floor_color")) w.floor_color = parse_color(*c);
  if (auto walls = root.child("walls"))
    for (const auto& e : walls->elements()) w.walls.push_back(parse_wall(e));
  if (auto boxes = root.child("boxes"))
    for (const auto& e : boxes->elements()) w.boxes.push_back(parse_box(e));
  if (auto polys = root.child("polygons"))
    for (const auto& e : polys->elements()) w.polygons.push_back(parse_polygon(e));
  if (w.walls.empty() && w.boxes.empty() && w.polygons.empty())
    root.fail("expected at least one wall, box or polygon");
  return w;
}

WorldGeometry load_world(const std::string& path) { return parse_world(YamlNode::load_file(path)); }

void save_world(const WorldGeometry& w, const std::string& path) {
  std::ostringstream os;
  os.precision(17);
  if (!w.name.empty()) os << "name: " << w.name << "\n";
  os << "floor_color: " << col(w.floor_color) << "\n";
  if (!w.walls.empty()) os << "walls:\n";
  for (const auto& x : w.walls)
    os << "  - {from: " << vec(x.start) << ", to: " << vec(x.end) << ", thickness: " << x.thickness
       << ", height: " << x.height << ", color: " << col(x.color) << "}\n";
  if (!w.boxes.empty()) os << "boxes:\n";
  for (const auto& x : w.boxes)
    os << "  - {center: " << vec(x.center) << ", size: " << vec(x.size) << ", yaw: " << x.yaw
       << ", height: " << x.height << ", color: " << col(x.color) << "}\n";
  if (!w.polygons.empty()) os << "polygons:\n";
  for (const auto& x : w.polygons) {
    os << "  - {vertices: [";
    for (std::size_t i = 0; i < x.vertices.size(); ++i) os << (i ? ", " : "") << vec(x.vertices[i]);
    os << "], height: " << x.height << ", color: " << col(x.color) << "}\n";
  }
  write_file_atomically(path, os.str());
}

}  // namespace world
