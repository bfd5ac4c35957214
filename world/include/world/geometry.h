#pragma once
// The static world: walls, boxes and polygons (furniture) with heights and
// colours, and the floor colour. Loaded from YAML (see scenarios/README.md,
// "World files") or made by the generators.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace world {

class YamlNode;

struct Color {
  std::uint8_t r = 200, g = 200, b = 200;  // sRGB
  bool operator==(const Color& o) const { return r == o.r && g == o.g && b == o.b; }
};

struct Wall {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // metres, centre line
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  double thickness = 0.1;  // metres, centred on the line
  double height = 2.5;     // metres
  Color color{225, 222, 215};
};

struct Box {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // metres
  Eigen::Vector2d size{1.0, 1.0};                     // metres, along its own x and y
  double yaw = 0.0;                                   // radians
  double height = 0.75;                               // metres
  Color color{140, 100, 60};
};

struct PolygonObstacle {
  std::vector<Eigen::Vector2d> vertices;  // metres, counter-clockwise or clockwise, simple
  double height = 0.75;
  Color color{110, 110, 130};
};

// Any obstacle as its outline on the floor, counter-clockwise.
struct Footprint {
  std::vector<Eigen::Vector2d> vertices;
  double height = 0.0;
  Color color;
};

struct Bounds {
  Eigen::Vector2d min{0.0, 0.0}, max{0.0, 0.0};
  Eigen::Vector2d size() const { return max - min; }
};

struct WorldGeometry {
  std::string name;
  std::vector<Wall> walls;
  std::vector<Box> boxes;
  std::vector<PolygonObstacle> polygons;
  Color floor_color{185, 185, 175};

  std::vector<Footprint> footprints() const;  // walls, then boxes, then polygons
  Bounds bounds() const;                      // of all footprints; zero size when empty
};

// Signed area (positive when counter-clockwise).
double signed_area(const std::vector<Eigen::Vector2d>& polygon);
bool point_in_polygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon);
// A simple polygon: >= 3 vertices, non-zero area, no two edges crossing.
bool is_simple_polygon(const std::vector<Eigen::Vector2d>& polygon);

// Strict loaders: unknown keys, wrong types, negative sizes and degenerate
// polygons throw InputError naming file, line and key.
WorldGeometry load_world(const std::string& path);
WorldGeometry parse_world(const YamlNode& root);
// Writes the YAML that load_world reads back (atomically).
void save_world(const WorldGeometry& world, const std::string& path);

}  // namespace world
