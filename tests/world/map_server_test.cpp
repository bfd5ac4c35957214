#include "world/map_server.h"

#include <gtest/gtest.h>

#include "shared_data.h"

#include <filesystem>
#include <fstream>

#include "world/input_error.h"
#include "scratch_dir.h"

namespace fs = std::filesystem;
using world::OccupancyGrid;

namespace {
fs::path temp_dir(const std::string& name) {
  const fs::path d = testing_util::scratch_dir(name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
}  // namespace

TEST(MapServer, RoundTripKeepsEveryCell) {
  OccupancyGrid g(7, 5, 0.1, {-1.5, 2.25}, OccupancyGrid::kFree);
  g.set(0, 0, OccupancyGrid::kOccupied);
  g.set(6, 4, OccupancyGrid::kOccupied);
  g.set(3, 2, OccupancyGrid::kUnknown);
  const fs::path dir = temp_dir("map_roundtrip");
  world::save_map_server(g, (dir / "m.yaml").string());
  EXPECT_TRUE(fs::exists(dir / "m.pgm"));
  const OccupancyGrid back = world::load_map_server((dir / "m.yaml").string());
  ASSERT_EQ(back.width(), 7);
  ASSERT_EQ(back.height(), 5);
  EXPECT_DOUBLE_EQ(back.resolution(), 0.1);
  EXPECT_EQ(back.origin(), Eigen::Vector2d(-1.5, 2.25));
  EXPECT_EQ(back.cells(), g.cells());
}

TEST(MapServer, ReadsTheUobFloorMap) {
  const std::string path = std::string(DSMCL_SHARED_DIR) + "/data/real/uob_lgfloor/lgfloor.yaml";
  DSMCL_REQUIRE_SHARED_FILE(path);
  const OccupancyGrid g = world::load_map_server(path);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.05);
  EXPECT_GT(g.width(), 100);
  EXPECT_GT(g.count(OccupancyGrid::kOccupied), 1000u);
  EXPECT_GT(g.count(OccupancyGrid::kFree), 10000u);
}

TEST(MapServer, NegateFlipsTheMeaningOfGrey) {
  const fs::path dir = temp_dir("map_negate");
  OccupancyGrid g(2, 1, 1.0, {0, 0}, OccupancyGrid::kFree);
  g.set(1, 0, OccupancyGrid::kOccupied);
  world::save_map_server(g, (dir / "m.yaml").string());
  write(dir / "n.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n");
  const OccupancyGrid n = world::load_map_server((dir / "n.yaml").string());
  EXPECT_EQ(n.at(0, 0), OccupancyGrid::kOccupied);  // 254 read as p = 0.996
  EXPECT_EQ(n.at(1, 0), OccupancyGrid::kFree);
}

TEST(MapServer, BadInputNamesTheKey) {
  const fs::path dir = temp_dir("map_bad");
  auto key_of = [&](const std::string& yaml) {
    write(dir / "b.yaml", yaml);
    try {
      world::load_map_server((dir / "b.yaml").string());
    } catch (const world::InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_of("image: missing.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"), "image");
  EXPECT_EQ(key_of("image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\n"), "resolution");
  EXPECT_EQ(key_of("image: m.pgm\nresolution: 1\norigin: [0, 0]\n"), "origin");
  EXPECT_EQ(key_of("image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\ncolour: 1\n"), "colour");
  EXPECT_EQ(key_of("resolution: 1\norigin: [0, 0, 0]\n"), "image");
  write(dir / "junk.pgm", "not an image");
  EXPECT_EQ(key_of("image: junk.pgm\nresolution: 1\norigin: [0, 0, 0]\n"), "image");
}

// The image header is read before the decoder allocates what it claims.
TEST(MapServer, ImageHeadersAreCheckedBeforeDecoding) {
  const fs::path dir = temp_dir("map_headers");
  const auto error_for = [&](const std::string& image_bytes) -> std::string {
    std::ofstream(dir / "m.pgm", std::ios::binary) << image_bytes;
    write(dir / "m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
    try {
      world::load_map_server((dir / "m.yaml").string());
    } catch (const world::InputError& e) {
      EXPECT_EQ(e.line(), 1);
      EXPECT_EQ(e.key(), "image");
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_for("P5\n1000000 1000000\n255\n").find("at most 5e+07 cells, got 1000000 x 1000000"),
            std::string::npos);
  EXPECT_NE(error_for("P5\n0 0\n255\n").find("at least 1 x 1 cells"), std::string::npos);
  EXPECT_NE(error_for("P5\n# a comment\n40 30\n255\n" + std::string(100, '\0')).find("image truncated"),
            std::string::npos);
  EXPECT_NE(error_for("P5\n4 x\n255\n").find("expected a PNM header"), std::string::npos);
  EXPECT_NE(error_for(std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x0f\x42\x40\0\x0f\x42\x40", 24)).find("at most 5e+07"),
            std::string::npos);
  EXPECT_NE(error_for("GIF89a").find("expected a PGM (or other PNM), PNG or BMP image"), std::string::npos);
  // A well-formed 3 x 2 PGM still loads.
  std::ofstream(dir / "m.pgm", std::ios::binary) << "P5\n# ok\n3 2\n255\n" << std::string("\0\xfe\xfe\xfe\xfe\0", 6);
  const OccupancyGrid g = world::load_map_server((dir / "m.yaml").string());
  EXPECT_EQ(g.width(), 3);
  EXPECT_EQ(g.height(), 2);
  EXPECT_EQ(g.at(0, 1), OccupancyGrid::kOccupied);  // the image's top-left pixel is the map's top row
}
