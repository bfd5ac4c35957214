// Golden hash (Box2D's habit): a fixed seed and a fixed step give the same
// poses and ranges, bit for bit, on every run and build (-ffp-contract=off).
#include <gtest/gtest.h>

#include <cstdio>

#include "sim/example_scenes.h"
#include "sim/stream_loop.h"
#include "sim/seeding.h"
#include "sim/simulator.h"

namespace {

std::uint64_t hash_run(std::uint64_t seed, double duration_s) {
  sim::Simulator s(sim::office_patrol_config(seed, duration_s));
  std::uint64_t h = sim::kFnvOffsetBasis;
  auto add_pose = [&h](double stamp, const world::Pose2& p) {
    const double v[4] = {stamp, p.x, p.y, p.theta};
    h = sim::fnv1a(v, sizeof v, h);
  };
  sim::for_each_measurement(s, [&](const world::Measurement& m) {
    if (auto g = std::get_if<world::GroundTruth>(&m)) add_pose(g->stamp, g->pose);
    if (auto o = std::get_if<world::OdometryReading>(&m)) add_pose(o->stamp, o->pose);
    if (auto l = std::get_if<world::LaserScan>(&m)) h = sim::fnv1a(l->ranges.data(), l->ranges.size() * sizeof(float), h);
  });
  return h;
}

}  // namespace

TEST(Determinism, OfficePatrolMatchesTheGoldenHash) {
  const std::uint64_t h = hash_run(42, 20.0);
  std::printf("office patrol, seed 42, 20 s: hash 0x%016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, hash_run(42, 20.0));
  EXPECT_NE(h, hash_run(43, 20.0));
  // Committed constant (Debian 12, glibc 2.36, Box2D 2.4.1, x86-64): update it only
  // for an intended change of the simulation, and say so in the commit.
  EXPECT_EQ(h, 0x82209b70eed9d0ebULL);
}
