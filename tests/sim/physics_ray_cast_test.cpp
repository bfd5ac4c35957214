// Physics::cast_ray (the walls' grid plus the obstacles) against
// Physics::cast_ray_reference (b2World::RayCast through Box2D's tree with the
// old closest-hit callback), bit for bit, on random rays of every kind:
// origins inside and outside walls and outside the floor, rays aimed at
// corners and grazing them, along faces, axis-aligned, very short and very
// long, from the robot's sensor; in several worlds, and with moving
// obstacles and the robot after some physics steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "physics.h"
#include "world/generators.h"
#include "world/occupancy_grid.h"

namespace {

struct Ray {
  Eigen::Vector2d origin, direction;
  double range;
};

Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

class RayMaker {
 public:
  RayMaker(const world::WorldGeometry& world, std::uint64_t seed) : bounds_(world.bounds()), rng_(seed) {
    for (const auto& f : world.footprints()) {
      for (std::size_t i = 0; i < f.vertices.size(); ++i) {
        vertices_.push_back(f.vertices[i]);
        edges_.push_back({f.vertices[i], f.vertices[(i + 1) % f.vertices.size()]});
      }
    }
  }

  Ray next() {
    const Eigen::Vector2d o = point(3.0);
    switch (pick(9)) {
      case 0: return {o, unit(angle()), real(0.05, 10.0)};
      case 1: return {o, unit(angle()), real(10.0, 80.0)};  // leaves the floor
      case 2: {  // aimed at a corner, exactly or by a hair to either side
        const Eigen::Vector2d to = vertex() - o;
        const double hairs[] = {0.0, 1e-9, -1e-9, 1e-7, -1e-7, 1e-6, -1e-6, 1e-4, -1e-4};
        const double range = pick(2) == 0 ? to.norm() : to.norm() * real(0.5, 2.0);  // ends on it or not
        return {o, unit(std::atan2(to.y(), to.x()) + hairs[pick(9)]), range};
      }
      case 3: return {vertex(), unit(angle()), real(0.05, 10.0)};  // from a corner
      case 4: {  // along a face, starting on its line
        const auto& [a, b] = edges_[pick(edges_.size())];
        const double s = real(-1.0, 2.0);
        const Eigen::Vector2d d = (b - a).normalized() * (pick(2) == 0 ? 1.0 : -1.0);
        return {a + s * (b - a), d, real(0.05, 10.0)};
      }
      case 5: return {o, unit(M_PI_2 * static_cast<double>(pick(4))), real(0.05, 20.0)};  // axis-aligned
      case 6: return {o, unit(angle()), real(1e-4, 0.05)};                                 // very short
      case 7: {  // from far outside the floor towards it
        const Eigen::Vector2d c = 0.5 * (bounds_.min + bounds_.max);
        const Eigen::Vector2d from = c + (bounds_.size().norm() * real(0.6, 1.5)) * unit(angle());
        const Eigen::Vector2d to = point(0.0) - from;
        return {from, to.normalized(), to.norm() * real(0.5, 1.5)};
      }
      default: {  // to a point on a face, so the ray ends on it
        const auto& [a, b] = edges_[pick(edges_.size())];
        const Eigen::Vector2d to = a + real(0.0, 1.0) * (b - a) - o;
        return {o, to.normalized(), to.norm()};
      }
    }
  }
  Eigen::Vector2d point(double margin) {
    return {real(bounds_.min.x() - margin, bounds_.max.x() + margin),
            real(bounds_.min.y() - margin, bounds_.max.y() + margin)};
  }

 private:
  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  double real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double angle() { return real(-M_PI, M_PI); }
  Eigen::Vector2d vertex() { return vertices_[pick(vertices_.size())]; }

  world::Bounds bounds_;
  std::mt19937_64 rng_;
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges_;
};

bool same_bits(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || std::memcmp(&*a, &*b, sizeof(double)) == 0;
}

std::string describe(const Ray& r, const std::optional<double>& got, const std::optional<double>& want) {
  std::ostringstream s;
  s.precision(17);
  s << "origin (" << r.origin.x() << ", " << r.origin.y() << ") direction (" << r.direction.x() << ", "
    << r.direction.y() << ") range " << r.range << ": cast_ray " << (got ? std::to_string(*got) : "none")
    << std::hexfloat << " (" << got.value_or(0.0) << ") reference " << (want ? std::to_string(*want) : "none") << " ("
    << want.value_or(0.0) << ")";
  return s.str();
}

// What a batch of rays came to: every ray must agree, and the batch must
// have both hits and misses for the agreement to mean something.
struct Tally {
  int rays = 0, hits = 0, mismatches = 0;
  void cast(const sim::Physics& physics, const Ray& r) {
    const std::optional<double> got = physics.cast_ray(r.origin, r.direction, r.range);
    const std::optional<double> want = physics.cast_ray_reference(r.origin, r.direction, r.range);
    ++rays;
    hits += want.has_value();
    if (!same_bits(got, want) && ++mismatches <= 5) ADD_FAILURE() << describe(r, got, want);
  }
  void expect_exact(const std::string& what) const {
    EXPECT_EQ(mismatches, 0) << what << ": " << mismatches << " of " << rays << " rays differ";
    EXPECT_GT(hits, rays / 10) << what;
    EXPECT_LT(hits, rays - rays / 20) << what;
  }
};

sim::RobotConfig robot_at(const world::Pose2& pose) {
  sim::RobotConfig r;
  r.start = pose;
  return r;
}

// A world of everything the pieces can be: walls at odd angles meeting in
// sharp corners, a rotated box, a concave polygon (split into convex pieces)
// and a box overlapping a wall.
world::WorldGeometry odd_shapes() {
  world::WorldGeometry w;
  w.name = "odd_shapes";
  w.walls = {{{0.0, 0.0}, {12.0, 0.0}}, {{12.0, 0.0}, {12.0, 9.0}}, {{12.0, 9.0}, {0.0, 9.0}},
             {{0.0, 9.0}, {0.0, 0.0}},  {{3.0, 2.0}, {7.3, 6.1}},   {{7.3, 6.1}, {9.9, 1.7}}};
  w.walls[4].thickness = 0.07;
  world::Box rotated_box;
  rotated_box.center = {2.5, 7.0}, rotated_box.size = {1.2, 0.6}, rotated_box.yaw = 0.61;
  world::Box on_wall;
  on_wall.center = {12.0, 4.0}, on_wall.size = {0.8, 0.8};
  w.boxes = {rotated_box, on_wall};
  world::PolygonObstacle l_shape;
  l_shape.vertices = {{8.0, 6.5}, {10.5, 6.5}, {10.5, 8.2}, {9.6, 8.2}, {9.6, 7.3}, {8.0, 7.3}};
  w.polygons = {l_shape};
  return w;
}

std::vector<std::pair<std::string, world::WorldGeometry>> worlds() {
  world::OfficeParams big;
  big.width = 34.0, big.depth = 15.0, big.rooms_above = 5, big.rooms_below = 6, big.wall_thickness = 0.15;
  world::OfficeParams bare;
  bare.furniture = false;
  return {
      {"office", world::make_office()},
      {"big office", world::make_office(big)},
      {"bare office", world::make_office(bare)},
      {"office rotated", world::rotated(world::make_office(), 0.37)},
      {"corridor", world::make_corridor()},
      {"symmetric corridor", world::make_symmetric_corridor()},
      {"paper office", world::load_world(DSMCL_SOURCE_DIR "/scenarios/worlds/paper_office.yaml")},
      {"office from its grid", world::geometry_from_grid(world::rasterize(world::make_office(), {0.05, 0.5, false}))},
      {"odd shapes", odd_shapes()},
  };
}

TEST(PhysicsRayCast, SameAsBox2dTreeOnStaticWorlds) {
  int total = 0;
  for (const auto& [name, w] : worlds()) {
    const world::Bounds b = w.bounds();
    const Eigen::Vector2d centre = 0.5 * (b.min + b.max);  // a disc the rays must look through
    const sim::Physics physics(w, robot_at({centre.x(), centre.y(), 0.0}), {}, 0.01);
    RayMaker maker(w, 17);
    Tally tally;
    for (int i = 0; i < 20000; ++i) tally.cast(physics, maker.next());
    tally.expect_exact(name);
    total += tally.rays;
  }
  EXPECT_GE(total, 100000);
}

// Obstacles (circles and boxes, some crossing walls) walk and the robot
// drives, so their proxies move in Box2D's tree; rays also start at the
// laser, inside the robot's disc, which both queries must ignore.
TEST(PhysicsRayCast, SameAsBox2dTreeWithMovingObstaclesAndRobot) {
  const std::vector<std::pair<std::string, world::WorldGeometry>> cases = {
      {"office", world::make_office()},
      {"symmetric corridor", world::make_symmetric_corridor()},
      {"odd shapes", odd_shapes()}};
  int total = 0;
  for (const auto& [name, w] : cases) {
    const world::Bounds b = w.bounds();
    const Eigen::Vector2d centre = 0.5 * (b.min + b.max);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit_real(0.0, 1.0);
    std::vector<sim::ObstacleConfig> obstacles;
    for (int i = 0; i < 6; ++i) {
      sim::ObstacleConfig o;
      o.shape = i % 2 == 0 ? sim::ObstacleConfig::Shape::kCircle : sim::ObstacleConfig::Shape::kBox;
      o.radius = 0.15 + 0.1 * i;
      o.size = {0.3 + 0.1 * i, 0.25};
      o.yaw = 0.4 * i;
      o.waypoints = {{b.min.x() + unit_real(rng) * b.size().x(), b.min.y() + unit_real(rng) * b.size().y()}};
      obstacles.push_back(o);
    }
    sim::Physics physics(w, robot_at({centre.x(), centre.y(), 0.3}), obstacles, 0.01);
    RayMaker maker(w, 23);
    Tally tally;
    for (int step = 0; step < 300; ++step) {
      physics.set_robot_velocity(0.5, 0.8 * std::sin(0.05 * step));
      for (std::size_t i = 0; i < obstacles.size(); ++i)
        physics.set_obstacle_velocity(i, 0.8 * unit(0.7 * static_cast<double>(i) + 0.01 * step));
      physics.step();
      if (step % 10 != 0) continue;
      const world::Pose2 robot = physics.robot_pose();
      const Eigen::Vector2d laser = (robot * world::Pose2(0.1, 0.0, 0.0)).translation();
      for (int i = 0; i < 1000; ++i) {
        Ray r = maker.next();
        if (i % 4 == 0) r.origin = laser;
        if (i % 8 == 1) {  // at an obstacle, from wherever
          const Eigen::Vector2d to = physics.obstacle_position(i % obstacles.size()) - r.origin;
          r.direction = to.normalized(), r.range = to.norm() * 1.5;
        }
        tally.cast(physics, r);
      }
    }
    tally.expect_exact(name + " after steps");
    total += tally.rays;
  }
  EXPECT_GE(total, 60000);
}

// The hand-checkable case: a wall's face 4 m ahead reads 4 m, a box beside
// the ray does not count, and each cast_ray is counted (the reference is not).
TEST(PhysicsRayCast, ReadsTheFaceAheadAndCountsRays) {
  world::WorldGeometry w;
  w.walls = {{{4.05, -3.0}, {4.05, 3.0}}};  // 0.1 m thick: its west face at x = 4
  world::Box beside;
  beside.center = {2.0, 1.0}, beside.size = {1.0, 1.0};
  w.boxes = {beside};
  const sim::Physics physics(w, robot_at({-3.0, 0.0, 0.0}), {}, 0.01);
  EXPECT_EQ(physics.rays_cast(), 0u);
  const std::optional<double> r = physics.cast_ray({0.0, 0.0}, {1.0, 0.0}, 8.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 4.0, 1e-6);
  EXPECT_FALSE(physics.cast_ray({0.0, 0.0}, {1.0, 0.0}, 3.9).has_value());
  EXPECT_FALSE(physics.cast_ray({0.0, 0.0}, {-1.0, 0.0}, 8.0).has_value());  // the robot's disc is not a surface
  EXPECT_NEAR(physics.cast_ray({2.0, -2.0}, {0.0, 1.0}, 8.0).value_or(0.0), 2.5, 1e-6);
  physics.cast_ray_reference({0.0, 0.0}, {1.0, 0.0}, 8.0);
  EXPECT_EQ(physics.rays_cast(), 4u);
}

}  // namespace
