// Simulator speed: whole laser-only office runs (simulated seconds per wall
// second, ray casts per second) and the ray cast alone, Box2D against the
// grid ray caster of world/ as a baseline.
//   build-sim/tests/sim_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <cmath>

#include "physics.h"
#include "sim/example_scenes.h"
#include "sim/simulator.h"
#include "world/generators.h"
#include "world/occupancy_grid.h"
#include "world/ray_cast.h"

namespace {

// 1 robot, 181 beams at 10 Hz, 100 Hz physics, 2 moving obstacles, encoder
// odometry at 20 Hz, the default office: the speed target (>= 1000x).
void BM_OfficePatrolLaserOnly(benchmark::State& state) {
  const double duration = 60.0;
  double simulated = 0.0, rays = 0.0;
  for (auto _ : state) {
    sim::Simulator s(sim::office_patrol_config(1, duration));
    std::size_t count = 0;
    while (auto m = s.next()) {
      benchmark::DoNotOptimize(*m);
      ++count;
    }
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
  c.laser.enabled = false;
  for (auto _ : state) {
    sim::Simulator s(c);
    while (auto m = s.next()) benchmark::DoNotOptimize(*m);
    simulated += duration;
  }
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfficePatrolPhysicsOnly)->Unit(benchmark::kMillisecond);

// 360 rays from a corridor point, 8 m, against the office's static pieces.
void BM_Box2dRayCast(benchmark::State& state) {
  const world::WorldGeometry office = world::make_office();
  sim::RobotConfig robot;
  robot.start = world::Pose2(10.0, 5.2, 0.0);
  sim::Physics physics(office, robot, {}, 0.01);
  const Eigen::Vector2d origin(10.1, 5.2);
  std::vector<Eigen::Vector2d> directions;
  for (int i = 0; i < 360; ++i) directions.emplace_back(std::cos(i * M_PI / 180.0), std::sin(i * M_PI / 180.0));
  double sum = 0.0;
  for (auto _ : state)
    for (const auto& d : directions) sum += physics.cast_ray(origin, d, 8.0).value_or(8.0);
  benchmark::DoNotOptimize(sum);
  state.counters["rays_per_s"] = benchmark::Counter(360.0 * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["static_pieces"] = static_cast<double>(physics.static_piece_count());
}
BENCHMARK(BM_Box2dRayCast);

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
