#include "world/map_server.h"

#include <gtest/gtest.h>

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
  if (!fs::exists(path)) GTEST_SKIP() << "shared data not present: " << path;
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
