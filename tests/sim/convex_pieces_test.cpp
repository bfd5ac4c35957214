#include "sim/convex_pieces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "world/geometry.h"

namespace {

double total_area(const std::vector<sim::Polygon2>& pieces) {
  double a = 0;
  for (const auto& p : pieces) a += world::signed_area(p);
  return a;
}

void expect_valid(const std::vector<sim::Polygon2>& pieces, std::size_t max_vertices) {
  for (const auto& p : pieces) {
    EXPECT_TRUE(sim::is_convex(p));
    EXPECT_LE(p.size(), max_vertices);
    EXPECT_GT(world::signed_area(p), 0.0);
  }
}

}  // namespace

TEST(ConvexPieces, ConvexSquareComesBackWhole) {
  const auto pieces = sim::convex_pieces({{0, 0}, {0, 1}, {1, 1}, {1, 0}});  // clockwise
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_DOUBLE_EQ(world::signed_area(pieces[0]), 1.0);  // now counter-clockwise
}

TEST(ConvexPieces, LShapeSplitsInTwo) {
  // A 2 x 2 square missing its top-right 1 x 1 quarter: area 3, one reflex vertex.
  const auto pieces = sim::convex_pieces({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_EQ(pieces.size(), 2u);
  EXPECT_NEAR(total_area(pieces), 3.0, 1e-12);
  expect_valid(pieces, 8);
}

TEST(ConvexPieces, LargeConvexPolygonIsCutToEightVertices) {
  sim::Polygon2 circle;
  for (int i = 0; i < 20; ++i) circle.emplace_back(std::cos(2 * M_PI * i / 20), std::sin(2 * M_PI * i / 20));
  const auto pieces = sim::convex_pieces(circle, 8);
  EXPECT_GE(pieces.size(), 3u);  // 20 vertices need at least 3 pieces of <= 8
  EXPECT_NEAR(total_area(pieces), world::signed_area(circle), 1e-9);
  expect_valid(pieces, 8);
}

TEST(ConvexPieces, CombShape) {
  // Three teeth of width 1 and height 2 on a 5 x 1 base.
  const sim::Polygon2 comb{{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  const auto pieces = sim::convex_pieces(comb, 8);
  EXPECT_NEAR(total_area(pieces), 5.0 + 3 * 2.0, 1e-12);
  EXPECT_LE(pieces.size(), 6u);  // Hertel-Mehlhorn: at most 4 x the optimum (4 reflex vertices -> <= 5 + 1)
  expect_valid(pieces, 8);
}
