#pragma once
// Triangle meshes for the renderer (internal to cameras/): flat-shaded
// triangles with per-vertex normal and colour, counter-clockwise seen from
// outside (back faces are culled).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "cameras/scene.h"
#include "world/geometry.h"

namespace cameras::mesh {

struct Vertex {
  float position[3];
  float normal[3];
  std::uint8_t color[4];
};

using Mesh = std::vector<Vertex>;

// Triangles (index triples) of a simple counter-clockwise polygon, by ear clipping.
std::vector<int> triangulate(const std::vector<Eigen::Vector2d>& ccw_polygon);

// A counter-clockwise outline extruded from z0 to z1: side faces and a top cap.
void append_prism(Mesh& mesh, const std::vector<Eigen::Vector2d>& ccw_outline, double z0, double z1,
                  const world::Color& color);
// A horizontal, upward-facing polygon at height z.
void append_cap(Mesh& mesh, const std::vector<Eigen::Vector2d>& ccw_outline, double z, const world::Color& color);

// The static world: the floor (the world's bounds plus a margin) and every footprint extruded.
Mesh world_mesh(const world::WorldGeometry& world);
// The robot's body in its own frame (x forward), centred on the origin.
Mesh robot_body_mesh(const RobotAppearance& robot);
// The marker's two halves in the robot's frame at the marker's height.
Mesh marker_half_mesh(const RobotAppearance& robot, bool front);
// A cylinder of radius 1 and height 1, and a box 1 x 1 x 1 centred on the
// z axis, standing on z = 0 (scaled per obstacle).
Mesh unit_cylinder_mesh(const world::Color& color);
Mesh unit_box_mesh(const world::Color& color);

// Points on a circle of `radius` around the origin, counter-clockwise.
std::vector<Eigen::Vector2d> circle(double radius, int segments);

}  // namespace cameras::mesh
