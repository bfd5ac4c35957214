#include "world/geometry.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "world/input_error.h"
#include "world/yaml_reader.h"
#include "scratch_dir.h"

using world::InputError;
using world::YamlNode;

namespace {
world::WorldGeometry parse(const std::string& text) { return world::parse_world(YamlNode::load_string(text, "w.yaml")); }

InputError error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError("", 0, "", "");
}
}  // namespace

TEST(Polygon, AreaAndContainment) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(world::signed_area(square), 4.0);
  EXPECT_TRUE(world::point_in_polygon({1, 1}, square));
  EXPECT_FALSE(world::point_in_polygon({3, 1}, square));
  EXPECT_TRUE(world::is_simple_polygon(square));
  const std::vector<Eigen::Vector2d> bowtie{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  EXPECT_FALSE(world::is_simple_polygon(bowtie));
  EXPECT_FALSE(world::is_simple_polygon({{0, 0}, {1, 1}, {2, 2}}));  // zero area
  EXPECT_FALSE(world::is_simple_polygon({{0, 0}, {1, 1}}));
}

TEST(WorldGeometry, ParsesWallsBoxesPolygonsWithDefaults) {
  const auto w = parse(
      "name: room\nfloor_color: [10, 20, 30]\n"
      "walls:\n  - {from: [0, 0], to: [4, 0]}\n  - {from: [4, 0], to: [4, 3], thickness: 0.2, height: 3}\n"
      "boxes:\n  - {center: [1, 1], size: [0.5, 0.4], color: [1, 2, 3]}\n"
      "polygons:\n  - {vertices: [[2, 2], [3, 2], [2.5, 2.8]]}\n");
  EXPECT_EQ(w.name, "room");
  EXPECT_EQ(w.floor_color, (world::Color{10, 20, 30}));
  ASSERT_EQ(w.walls.size(), 2u);
  EXPECT_DOUBLE_EQ(w.walls[0].thickness, 0.1);
  EXPECT_DOUBLE_EQ(w.walls[1].height, 3.0);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_EQ(w.boxes[0].color, (world::Color{1, 2, 3}));
  ASSERT_EQ(w.polygons.size(), 1u);
  EXPECT_EQ(w.footprints().size(), 4u);
}

TEST(WorldGeometry, FootprintOfAWallByHand) {
  const auto w = parse("walls:\n  - {from: [0, 0], to: [4, 0], thickness: 0.2}\n");
  const auto f = w.footprints().at(0);
  EXPECT_NEAR(std::abs(world::signed_area(f.vertices)), 4.2 * 0.2, 1e-12);
  EXPECT_GT(world::signed_area(f.vertices), 0.0);  // counter-clockwise
  const auto b = w.bounds();
  EXPECT_NEAR(b.min.x(), -0.1, 1e-12);
  EXPECT_NEAR(b.max.x(), 4.1, 1e-12);
  EXPECT_NEAR(b.max.y(), 0.1, 1e-12);
}

TEST(WorldGeometry, ErrorsNameLineAndKey) {
  auto e = error_of("walls:\n  - {from: [0, 0], to: [1, 0], thickness: -0.1}\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "walls[0].thickness");
  e = error_of("walls:\n  - {from: [0, 0], to: [1, 0]}\nboxs: []\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "boxs");
  e = error_of("polygons:\n  - vertices: [[0, 0], [1, 1], [2, 2]]\n");
  EXPECT_EQ(e.key(), "polygons[0].vertices");
  e = error_of("walls:\n  - {from: [0, 0], to: [1, 0], color: [0, 0, 300]}\n");
  EXPECT_EQ(e.key(), "walls[0].color[2]");
  e = error_of("walls:\n  - {from: [0, 0], to: [0, 0]}\n");
  EXPECT_EQ(e.key(), "walls[0].to");
  e = error_of("boxes:\n  - {center: [0, 0], size: [1, 0]}\n");
  EXPECT_EQ(e.key(), "boxes[0].size");
  e = error_of("walls:\n  - {from: [0, 0], to: one}\n");
  EXPECT_EQ(e.key(), "walls[0].to");
  e = error_of("name: empty\n");
  EXPECT_NE(std::string(e.what()).find("at least one"), std::string::npos);
}

TEST(WorldGeometry, SaveLoadRoundTrip) {
  const auto w = parse(
      "walls:\n  - {from: [0, 0], to: [4, 0.5]}\nboxes:\n  - {center: [1, 1], size: [0.5, 0.4], yaw: 0.3}\n"
      "polygons:\n  - {vertices: [[2, 2], [3, 2], [2.5, 2.8]], height: 2}\n");
  const std::string path = (testing_util::scratch_dir("world_roundtrip") / "w.yaml").string();
  world::save_world(w, path);
  const auto back = world::load_world(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.walls.size(), 1u);
  EXPECT_EQ(back.walls[0].end, w.walls[0].end);
  EXPECT_DOUBLE_EQ(back.boxes[0].yaw, 0.3);
  EXPECT_DOUBLE_EQ(back.polygons[0].height, 2.0);
  EXPECT_EQ(back.polygons[0].vertices, w.polygons[0].vertices);
}
