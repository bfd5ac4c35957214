// The renderer's internal mesh builder (cameras/src/scene_mesh.h).
#include "scene_mesh.h"

#include <gtest/gtest.h>

namespace {

using namespace cameras::mesh;

double triangle_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

TEST(SceneMesh, EarClippingCoversANonConvexPolygon) {
  // An L: a 2 x 2 square without its top-right 1 x 1 quarter, area 3.
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  const std::vector<int> tri = triangulate(l);
  ASSERT_EQ(tri.size(), 3u * (l.size() - 2));
  double area = 0.0;
  for (std::size_t i = 0; i < tri.size(); i += 3) {
    const double a = triangle_area(l[tri[i]], l[tri[i + 1]], l[tri[i + 2]]);
    EXPECT_GT(a, 0.0);  // counter-clockwise: front faces seen from above
    area += a;
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST(SceneMesh, PrismHasOutwardSidesAndAnUpwardTop) {
  Mesh m;
  append_prism(m, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 0.0, 2.0, {10, 20, 30});
  ASSERT_EQ(m.size(), 4u * 6u + 2u * 3u);  // four side quads, a two-triangle top
  // The first side runs along y = 0: its normal points to -y, out of the square.
  EXPECT_FLOAT_EQ(m[0].normal[1], -1.0f);
  EXPECT_FLOAT_EQ(m.back().normal[2], 1.0f);
  EXPECT_FLOAT_EQ(m.back().position[2], 2.0f);
  EXPECT_EQ(m.back().color[2], 30);
}

TEST(SceneMesh, MarkerHalvesSplitAlongTheRobotsLateralAxis) {
  const cameras::RobotAppearance robot;
  for (bool front : {true, false}) {
    for (const Vertex& v : marker_half_mesh(robot, front)) {
      EXPECT_TRUE(front ? v.position[0] >= -1e-6f : v.position[0] <= 1e-6f);
      EXPECT_FLOAT_EQ(v.position[2], static_cast<float>(robot.marker_height()));
    }
  }
}

}  // namespace
