#include "world/generators.h"

#include <gtest/gtest.h>

#include <deque>
#include <stdexcept>

#include "world/generator_config.h"
#include "world/input_error.h"
#include "world/occupancy_grid.h"
#include "world/yaml_reader.h"

using world::OccupancyGrid;

namespace {
// Share of free lattice points p whose mirror -p (about `centre`) has the same value.
double symmetry_score(const OccupancyGrid& g, const Eigen::Vector2d& centre) {
  int same = 0, total = 0;
  for (double x = g.min_corner().x() + 0.013; x < g.max_corner().x(); x += 0.1)
    for (double y = g.min_corner().y() + 0.017; y < g.max_corner().y(); y += 0.1) {
      const Eigen::Vector2d p(x, y);
      if (!g.is_free(p)) continue;
      ++total;
      same += g.is_free(2 * centre - p);
    }
  return total ? static_cast<double>(same) / total : 0.0;
}

// Share of free cells reachable from `start` (doors connect every room).
double reachable_share(const OccupancyGrid& g, const Eigen::Vector2d& start) {
  std::vector<char> seen(g.cells().size(), 0);
  std::deque<world::CellIndex> q{g.cell_of(start)};
  std::size_t n = 0;
  while (!q.empty()) {
    auto c = q.front();
    q.pop_front();
    if (!g.in_bounds(c.col, c.row) || g.at(c.col, c.row) != OccupancyGrid::kFree) continue;
    char& s = seen[static_cast<std::size_t>(c.row) * g.width() + c.col];
    if (s) continue;
    s = 1;
    ++n;
    q.push_back({c.col + 1, c.row}), q.push_back({c.col - 1, c.row});
    q.push_back({c.col, c.row + 1}), q.push_back({c.col, c.row - 1});
  }
  return static_cast<double>(n) / g.count(OccupancyGrid::kFree);
}
}  // namespace

TEST(Office, EveryRoomIsReachableFromTheCorridor) {
  const world::OfficeParams p;
  const OccupancyGrid g = world::rasterize(world::make_office(p));
  const double corridor_y = 0.42 * (p.depth - p.corridor_width) + 0.5 * p.corridor_width;
  EXPECT_TRUE(g.is_free({0.5 * p.width, corridor_y}));
  EXPECT_GT(reachable_share(g, {0.5 * p.width, corridor_y}), 0.99);
  EXPECT_GT(g.count(OccupancyGrid::kFree) * 0.05 * 0.05, 0.7 * p.width * p.depth);
}

TEST(Office, IsNotSymmetricUnderHalfTurn) {
  const world::OfficeParams p;
  const OccupancyGrid g = world::rasterize(world::make_office(p));
  EXPECT_LT(symmetry_score(g, {0.5 * p.width, 0.5 * p.depth}), 0.97);  // symmetric one: > 0.999
}

TEST(Office, ScalesWithParameters) {
  world::OfficeParams p;
  p.width = 30.0;
  p.rooms_above = 5;
  const auto w = world::make_office(p);
  EXPECT_NEAR(w.bounds().size().x(), 30.1, 1e-9);
  world::OfficeParams bad;
  bad.corridor_width = 20.0;
  EXPECT_THROW(world::make_office(bad), std::invalid_argument);
}

TEST(SymmetricCorridor, IdenticalUnderHalfTurn) {
  const OccupancyGrid g = world::rasterize(world::make_symmetric_corridor());
  EXPECT_GT(symmetry_score(g, {0.0, 0.0}), 0.999);
  EXPECT_GT(reachable_share(g, {0.0, 0.0}), 0.99);
}

TEST(SymmetricCorridor, GeometryMapsOntoItself) {
  const auto w = world::make_symmetric_corridor();
  const auto r = world::rotated(w, M_PI);
  // Every rotated box coincides with some original box.
  for (const auto& b : r.boxes) {
    bool found = false;
    for (const auto& o : w.boxes) found = found || (o.center - b.center).norm() < 1e-9;
    EXPECT_TRUE(found) << b.center.transpose();
  }
}

TEST(Corridor, HasTheRequestedSize) {
  world::CorridorParams p;
  p.length = 12.0;
  p.width = 3.0;
  const auto b = world::make_corridor(p).bounds();
  EXPECT_NEAR(b.size().x(), 12.1, 1e-9);
  EXPECT_NEAR(b.size().y(), 3.1, 1e-9);
}

TEST(GeneratorConfig, ByNameWithParamsAndErrors) {
  const auto params = world::YamlNode::load_string("length: 8\nwidth: 1.5\n", "p.yaml");
  const auto w = world::generate_world("corridor", &params, params);
  EXPECT_NEAR(w.bounds().size().x(), 8.1, 1e-9);
  const auto bad_key = world::YamlNode::load_string("lenght: 8\n", "p.yaml");
  EXPECT_THROW(world::generate_world("corridor", &bad_key, bad_key), world::InputError);
  const auto bad_value = world::YamlNode::load_string("width: 0.1\n", "p.yaml");
  try {
    world::generate_world("corridor", &bad_value, bad_value);
    FAIL();
  } catch (const world::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corridor.width"), std::string::npos);
  }
  EXPECT_THROW(world::generate_world("castle", nullptr, params), world::InputError);
  EXPECT_NO_THROW(world::generate_world("office", nullptr, params));
  EXPECT_NO_THROW(world::generate_world("symmetric_corridor", nullptr, params));
}
