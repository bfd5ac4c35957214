// Simulator speed: whole laser-only office runs (simulated seconds per wall
// second, ray casts per second) and the ray cast alone: the walls' grid
// against Box2D's tree, and the occupancy-grid ray caster of world/ as a
// baseline.
//   build-sim/tests/sim_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "physics.h"
#include "sim/stream_loop.h"
#include "sim/example_scenes.h"
#include "sim/simulator.h"
#include "world/generators.h"
#include "world/occupancy_grid.h"
#include "world/ray_cast.h"

namespace {

Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

// 1 robot, 181 beams at 10 Hz, 100 Hz physics, 2 moving obstacles, encoder
// odometry at 20 Hz, the default office: the speed target (>= 1000x).
void BM_OfficePatrolLaserOnly(benchmark::State& state) {
  const double duration = 60.0;
  double simulated = 0.0, rays = 0.0;
  for (auto _ : state) {
    sim::Simulator s(sim::office_patrol_config(1, duration));
    std::size_t count = 0;
    sim::for_each_measurement(s, [&](const world::Measurement& m) {
      benchmark::DoNotOptimize(m);
      ++count;
    });
    simulated += duration;
    rays += static_cast<double>(s.rays_cast());
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfficePatrolLaserOnly)->Unit(benchmark::kMillisecond);

// Physics alone (laser off): what the 100 Hz Box2D step costs.
void BM_OfficePatrolPhysicsOnly(benchmark::State& state) {
  const double duration = 60.0;
  double simulated = 0.0;
  sim::SimulatorConfig c = sim::office_patrol_config(1, duration);
  c.robots[0].laser.enabled = false;
  for (auto _ : state) {
    sim::Simulator s(c);
    sim::for_each_measurement(s, [](const world::Measurement& m) { benchmark::DoNotOptimize(m); });
    simulated += duration;
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfficePatrolPhysicsOnly)->Unit(benchmark::kMillisecond);

// 360 rays from a corridor point, 8 m, against the office's static pieces:
// Physics::cast_ray (the walls' grid, sim/src/static_ray_index.h) beside
// Physics::cast_ray_reference (Box2D's dynamic tree, what cast_ray was).
template <bool kTree>
void BM_Box2dRayCast(benchmark::State& state) {
  const world::WorldGeometry office = world::make_office();
  sim::RobotConfig robot;
  robot.start = world::Pose2(10.0, 5.2, 0.0);
  sim::Physics physics(office, robot, {}, 0.01);
  const Eigen::Vector2d origin(10.1, 5.2);
  std::vector<Eigen::Vector2d> directions;
  for (int i = 0; i < 360; ++i) directions.push_back(unit(i * M_PI / 180.0));
  double sum = 0.0;
  for (auto _ : state)
    for (const auto& d : directions)
      sum += (kTree ? physics.cast_ray_reference(origin, d, 8.0) : physics.cast_ray(origin, d, 8.0)).value_or(8.0);
  benchmark::DoNotOptimize(sum);
  state.counters["rays_per_s"] = benchmark::Counter(360.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["static_pieces"] = static_cast<double>(physics.static_piece_count());
}
BENCHMARK_TEMPLATE(BM_Box2dRayCast, true)->Name("BM_Box2dRayCast/tree");
BENCHMARK_TEMPLATE(BM_Box2dRayCast, false)->Name("BM_Box2dRayCast/grid");

// A laser's view: 181 beams over 180 degrees, 8 m, from 200 poses drawn in
// the floor's free space (rooms, corridor, near walls). Tree beside grid.
template <bool kTree>
void scan_ray_casts(benchmark::State& state, const sim::SimulatorConfig& c) {
  sim::Physics physics(c.world, c.robots[0].robot, c.obstacles, 0.01);
  const world::OccupancyGrid grid = world::rasterize(c.world, {0.05, 0.5, false});
  const world::Bounds bounds = c.world.bounds();
  std::mt19937_64 rng(3);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> rays;  // origin, direction
  while (rays.size() < 200 * 181) {
    const Eigen::Vector2d p(std::uniform_real_distribution<double>(bounds.min.x(), bounds.max.x())(rng),
                            std::uniform_real_distribution<double>(bounds.min.y(), bounds.max.y())(rng));
    if (world::cast_ray(grid, p, 0.0, 0.2)) continue;  // a wall within 0.2 m east: not where a laser is
    const double heading = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    for (int i = 0; i <= 180; ++i) rays.emplace_back(p, unit(heading + (i - 90) * M_PI / 180.0));
  }
  double sum = 0.0;
  for (auto _ : state)
    for (const auto& [p, d] : rays)
      sum += (kTree ? physics.cast_ray_reference(p, d, 8.0) : physics.cast_ray(p, d, 8.0)).value_or(8.0);
  benchmark::DoNotOptimize(sum);
  const double cast = static_cast<double>(rays.size()) * static_cast<double>(state.iterations());
  state.counters["rays_per_s"] = benchmark::Counter(cast, benchmark::Counter::kIsRate);
  state.counters["static_pieces"] = static_cast<double>(physics.static_piece_count());
}

// The default office with the patrol's person and trolley in the corridor.
template <bool kTree>
void BM_OfficeScanRayCast(benchmark::State& state) {
  scan_ray_casts<kTree>(state, sim::office_patrol_config(1, 1.0));
}
BENCHMARK_TEMPLATE(BM_OfficeScanRayCast, true)->Name("BM_OfficeScanRayCast/tree")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_OfficeScanRayCast, false)->Name("BM_OfficeScanRayCast/grid")->Unit(benchmark::kMillisecond);

// The paper's office (56 m corridor, 28 offices, a lobby): more pieces, longer floor.
template <bool kTree>
void BM_PaperOfficeScanRayCast(benchmark::State& state) {
  sim::SimulatorConfig c;
  c.world = world::load_world(DSMCL_SOURCE_DIR "/scenarios/worlds/paper_office.yaml");
  c.robots[0].robot.start = world::Pose2(-10.0, -10.0, 0.0);  // out of the rays' way
  scan_ray_casts<kTree>(state, c);
}
BENCHMARK_TEMPLATE(BM_PaperOfficeScanRayCast, true)
    ->Name("BM_PaperOfficeScanRayCast/tree")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_PaperOfficeScanRayCast, false)
    ->Name("BM_PaperOfficeScanRayCast/grid")
    ->Unit(benchmark::kMillisecond);

// Baseline: the same rays on a 5 cm occupancy grid (world::cast_ray).
void BM_GridRayCast(benchmark::State& state) {
  const world::OccupancyGrid grid = world::rasterize(world::make_office(), {0.05, 0.5, false});
  const Eigen::Vector2d origin(10.1, 5.2);
  double sum = 0.0;
  for (auto _ : state)
    for (int i = 0; i < 360; ++i) sum += world::cast_ray(grid, origin, i * M_PI / 180.0, 8.0).value_or(8.0);
  benchmark::DoNotOptimize(sum);
  state.counters["rays_per_s"] = benchmark::Counter(360.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GridRayCast);

}  // namespace

BENCHMARK_MAIN();
