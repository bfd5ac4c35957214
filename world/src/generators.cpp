#include "world/generators.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace world {
namespace {

using Gaps = std::vector<std::pair<double, double>>;  // open intervals along the wall

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

struct WallStyle {
  double thickness, height;
};

// A straight wall from `a` to `b` with openings, gaps given as distances along it.
void add_wall(WorldGeometry& w, Eigen::Vector2d a, Eigen::Vector2d b, Gaps gaps, const WallStyle& s) {
  const double len = (b - a).norm();
  const Eigen::Vector2d dir = (b - a) / len;
  std::sort(gaps.begin(), gaps.end());
  double pos = 0.0;
  for (const auto& g : gaps) {
    if (g.first - pos > 1e-6) w.walls.push_back({a + dir * pos, a + dir * g.first, s.thickness, s.height, {}});
    pos = std::max(pos, g.second);
  }
  if (len - pos > 1e-6) w.walls.push_back({a + dir * pos, b, s.thickness, s.height, {}});
}

void add_outline(WorldGeometry& w, Eigen::Vector2d lo, Eigen::Vector2d hi, const WallStyle& s) {
  add_wall(w, lo, {hi.x(), lo.y()}, {}, s);
  add_wall(w, {hi.x(), lo.y()}, hi, {}, s);
  add_wall(w, hi, {lo.x(), hi.y()}, {}, s);
  add_wall(w, {lo.x(), hi.y()}, lo, {}, s);
}

// Cumulative room edges from relative widths (deterministic, uneven).
std::vector<double> room_edges(double x0, double x1, int n, double phase) {
  std::vector<double> widths;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    widths.push_back(1.0 + 0.35 * std::sin(1.7 * i + phase));
    sum += widths.back();
  }
  std::vector<double> edges{x0};
  for (double wd : widths) edges.push_back(edges.back() + (x1 - x0) * wd / sum);
  edges.back() = x1;
  return edges;
}

const Color kDesk{150, 105, 60}, kShelf{90, 90, 120}, kCabinet{120, 130, 110};

}  // namespace

WorldGeometry make_office(const OfficeParams& p) {
  require(p.width >= 6.0, "office.width: expected >= 6 m");
  require(p.depth >= 6.0, "office.depth: expected >= 6 m");
  require(p.corridor_width >= 1.0 && p.corridor_width <= p.depth - 4.0,
          "office.corridor_width: expected between 1 m and depth - 4 m");
  require(p.rooms_above >= 1 && p.rooms_below >= 1, "office.rooms_above/rooms_below: expected >= 1");
  require(p.door_width >= 0.6, "office.door_width: expected >= 0.6 m");
  require(p.width / std::max(p.rooms_above, p.rooms_below) >= 2.0 * p.door_width + 0.5,
          "office.width: too narrow for that many rooms (expected >= 2 door widths + 0.5 m per room)");
  require(p.wall_thickness > 0.0 && p.wall_height > 0.0, "office.wall_thickness/wall_height: expected > 0");
  const WallStyle s{p.wall_thickness, p.wall_height};
  WorldGeometry w;
  w.name = "office";
  add_outline(w, {0, 0}, {p.width, p.depth}, s);
  // Corridor a little below the middle: rooms above are deeper than below.
  const double c_lo = 0.42 * (p.depth - p.corridor_width), c_hi = c_lo + p.corridor_width;

  auto side = [&](int n, double wall_y, double far_y, double phase, bool above) {
    const std::vector<double> e = room_edges(0.0, p.width, n, phase);
    Gaps doors;
    for (int i = 0; i < n; ++i) {
      const double room_w = e[i + 1] - e[i];
      const double f = 0.2 + 0.6 * (0.5 + 0.5 * std::sin(2.3 * i + phase + 0.4));  // door position in the room
      const double centre = e[i] + std::clamp(f * room_w, p.door_width, room_w - p.door_width);
      doors.push_back({centre - 0.5 * p.door_width, centre + 0.5 * p.door_width});
      if (i > 0) add_wall(w, {e[i], wall_y}, {e[i], far_y}, {}, s);
      if (!p.furniture) continue;
      const double dir = above ? 1.0 : -1.0, room_d = std::abs(far_y - wall_y);
      // A desk against the far wall, placed differently in every room.
      const double desk_x = e[i] + room_w * (0.3 + 0.4 * (0.5 + 0.5 * std::cos(1.3 * i + phase)));
      w.boxes.push_back({{desk_x, far_y - dir * 0.55}, {1.4, 0.7}, 0.0, 0.75, kDesk});
      // A shelf along a side wall in every other room; a cabinet in the rest.
      if ((i + (above ? 0 : 1)) % 2 == 0)
        w.boxes.push_back({{e[i] + 0.3, wall_y + dir * room_d * 0.55}, {0.4, std::min(1.6, 0.5 * room_d)}, 0.0, 1.8, kShelf});
      else
        w.boxes.push_back({{e[i + 1] - 0.5, wall_y + dir * 0.8}, {0.6, 0.6}, 0.3 * i, 1.1, kCabinet});
    }
    add_wall(w, {0.0, wall_y}, {p.width, wall_y}, doors, s);
  };
  side(p.rooms_below, c_lo, 0.0, 0.0, false);
  side(p.rooms_above, c_hi, p.depth, 1.1, true);
  if (p.furniture) {
    // A bench in the corridor near one end breaks its translational symmetry.
    w.boxes.push_back({{0.18 * p.width, c_lo + 0.3}, {1.2, 0.4}, 0.0, 0.45, kCabinet});
  }
  return w;
}

WorldGeometry make_corridor(const CorridorParams& p) {
  require(p.length > 1.0, "corridor.length: expected > 1 m");
  require(p.width > 0.6, "corridor.width: expected > 0.6 m");
  require(p.wall_thickness > 0.0 && p.wall_height > 0.0, "corridor.wall_thickness/wall_height: expected > 0");
  WorldGeometry w;
  w.name = "corridor";
  add_outline(w, {-0.5 * p.length, -0.5 * p.width}, {0.5 * p.length, 0.5 * p.width}, {p.wall_thickness, p.wall_height});
  return w;
}

WorldGeometry rotated(const WorldGeometry& in, double a) {
  double c = std::cos(a), s = std::sin(a);
  // Exact quarter turns, so a rotated copy lands on the same cell borders.
  if (std::abs(c) < 1e-12) c = 0.0;
  if (std::abs(s) < 1e-12) s = 0.0;
  auto rot = [&](const Eigen::Vector2d& v) { return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y()); };
  WorldGeometry w = in;
  for (auto& x : w.walls) x.start = rot(x.start), x.end = rot(x.end);
  for (auto& x : w.boxes) x.center = rot(x.center), x.yaw += a;
  for (auto& x : w.polygons)
    for (auto& v : x.vertices) v = rot(v);
  return w;
}

WorldGeometry make_symmetric_corridor(const SymmetricParams& p) {
  require(p.length >= 6.0, "symmetric.length: expected >= 6 m");
  require(p.corridor_width >= 1.0, "symmetric.corridor_width: expected >= 1 m");
  require(p.room_depth >= 2.0, "symmetric.room_depth: expected >= 2 m");
  require(p.rooms_per_side >= 1, "symmetric.rooms_per_side: expected >= 1");
  require(p.door_width >= 0.6 && p.length / p.rooms_per_side >= 2.0 * p.door_width + 0.5,
          "symmetric.door_width: expected >= 0.6 m and rooms >= 2 door widths + 0.5 m wide");
  require(p.wall_thickness > 0.0 && p.wall_height > 0.0, "symmetric.wall_thickness/wall_height: expected > 0");
  const WallStyle s{p.wall_thickness, p.wall_height};
  const double hl = 0.5 * p.length, hc = 0.5 * p.corridor_width, top = hc + p.room_depth;

  // Build the north half (corridor wall with doors, dividers, furniture), then
  // add its copy rotated by 180 degrees: the result is exactly symmetric.
  WorldGeometry half;
  const std::vector<double> e = room_edges(-hl, hl, p.rooms_per_side, 0.6);
  Gaps doors;
  for (int i = 0; i < p.rooms_per_side; ++i) {
    const double room_w = e[i + 1] - e[i];
    const double centre = e[i] + std::clamp((0.25 + 0.15 * i) * room_w, p.door_width, room_w - p.door_width);
    doors.push_back({centre - 0.5 * p.door_width + hl, centre + 0.5 * p.door_width + hl});
    if (i > 0) add_wall(half, {e[i], hc}, {e[i], top}, {}, s);
    if (p.furniture) {
      half.boxes.push_back({{e[i] + 0.35 * room_w, top - 0.55}, {1.4, 0.7}, 0.0, 0.75, kDesk});
      half.boxes.push_back({{e[i + 1] - 0.35, hc + 0.5 * p.room_depth}, {0.4, 1.2}, 0.0, 1.8, kShelf});
    }
  }
  add_wall(half, {-hl, hc}, {hl, hc}, doors, s);
  add_wall(half, {-hl, top}, {hl, top}, {}, s);
  add_wall(half, {hl, -top}, {hl, top}, {}, s);  // east end wall; its rotation is the west one

  WorldGeometry w = half;
  const WorldGeometry other = rotated(half, M_PI);
  w.walls.insert(w.walls.end(), other.walls.begin(), other.walls.end());
  w.boxes.insert(w.boxes.end(), other.boxes.begin(), other.boxes.end());
  w.name = "symmetric_corridor";
  return w;
}

}  // namespace world
