// Speed of the particle filter (issue 7, "Speed"). Reproduce with
//   build-loc/tests/localization_bench
// Figures: ns per particle-beam (likelihood field), expected-range lookups
// per second (beam model), whole update time against the particle count;
// camera updates (issue 13) per particle per camera beside the laser update:
//   build-loc/tests/localization_bench --benchmark_filter='Detection|LaserPerParticle'
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <memory>
#include <string>
#include <random>

#include "localization/mcl.h"
#include "localization/sensor/detection_model.h"
#include "localization/sensor/robot_detection.h"
#include "world/visibility_raster.h"
#include "localization/sensor/beam_model.h"
#include "localization/sensor/likelihood_field.h"
#include "localization/thread_pool.h"
#include "office_driver.h"
#include "world/generators.h"
#include "world/portable_math.h"
#include "world/random.h"

namespace {

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// A 30 m x 30 m office at 5 cm (600 x 600 cells plus margin).
std::shared_ptr<const world::OccupancyGrid> big_office() {
  static const auto grid = [] {
    world::OfficeParams p;
    p.width = 30.0;
    p.depth = 30.0;
    p.corridor_width = 2.5;
    p.rooms_above = 5;
    p.rooms_below = 6;
    return std::make_shared<const world::OccupancyGrid>(world::rasterize(world::make_office(p)));
  }();
  return grid;
}

// A real 181-beam scan seen in the 30 m office (max_range metres).
world::LaserScan big_office_scan(double max_range) {
  localization_test::DriverOptions o;
  o.max_range = max_range;
  localization_test::OfficeDriver d(big_office(), {{8.0, 13.5}, {20.0, 13.5}}, 0, o, 1);
  return d.scan();
}

// n particles uniform over the map's free cells (the global-localization case:
// scattered memory reads).
localization::ParticleSet scattered(const world::OccupancyGrid& g, std::size_t n) {
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < g.cells().size(); ++i)
    if (g.cells()[i] == world::OccupancyGrid::kFree) free.push_back(i);
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  localization::ParticleSet p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = free[pick(rng)];
    const Eigen::Vector2d centre = g.cell_center(static_cast<int>(c % g.width()), static_cast<int>(c / g.width()));
    p.x[i] = centre.x();
    p.y[i] = centre.y();
    p.theta[i] = -M_PI + 2.0 * M_PI * unit(rng);
  }
  p.set_uniform_weights();
  return p;
}

constexpr std::size_t kParticles = 100000;

// n particles around the scan pose (tracking): sigma 0.2 m, 0.1 rad.
localization::ParticleSet clustered(std::size_t n) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> unit(0.0, 1.0);
  localization::ParticleSet p;
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = 8.0 + 0.2 * unit(rng);
    p.y[i] = 13.5 + 0.2 * unit(rng);
    p.theta[i] = 0.1 * unit(rng);
  }
  p.set_uniform_weights();
  return p;
}

void BM_LikelihoodField(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  localization::LikelihoodFieldModel model(localization::LikelihoodFieldParams{}, *big_office());
  model.set_use_avx2(state.range(2) == 0);
  const localization::FieldScan scan = model.read(big_office_scan(30.0));  // every beam returns: 60 used
  const localization::ParticleSet p = state.range(1) ? clustered(kParticles) : scattered(*big_office(), kParticles);
  std::vector<double> out(kParticles);
  localization::ThreadPool pool(threads);
  for (auto _ : state) {
    pool.parallel_for(kParticles, [&](std::size_t b, std::size_t e) {
      model.log_likelihoods(scan, localization::Field::kDefault, p, b, e, out.data() + b);
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["beams"] = static_cast<double>(scan.beam_count());
  state.counters["avx2"] = model.uses_avx2();
  // Shown in seconds per particle-beam: "2.5n" reads 2.5 ns.
  state.counters["per_particle_beam"] = benchmark::Counter(static_cast<double>(kParticles * scan.beam_count()),
                                                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
// Args: threads, particles clustered (1: tracking, within 0.5 m) or
// scattered (0: global), and the kernel: 0 as chosen at run time (AVX2 when
// the CPU has it), 1 the portable one.
BENCHMARK(BM_LikelihoodField)
    ->ArgsProduct({{1, 2}, {0, 1}, {0}})
    ->Args({1, 0, 1})
    ->Args({1, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Both fields in one pass (TrackingFieldChoice, while a compact hypothesis is
// tracked): 100 000 particles around one pose, one thread; arg: the kernel
// as above (0 chosen at run time, 1 portable).
void BM_LikelihoodFieldWithTrackingField(benchmark::State& state) {
  localization::LikelihoodFieldModel model(localization::LikelihoodFieldParams{}, *big_office());
  model.set_use_avx2(state.range(0) == 0);
  const localization::FieldScan scan = model.read(big_office_scan(30.0));
  const localization::ParticleSet p = clustered(kParticles);
  std::vector<double> out(kParticles), tracking(kParticles);
  for (auto _ : state) {
    model.log_likelihood_pairs(scan, p, 0, kParticles, out.data(), tracking.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::DoNotOptimize(tracking.data());
  }
  state.counters["per_particle_beam"] = benchmark::Counter(static_cast<double>(kParticles * scan.beam_count()),
                                                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LikelihoodFieldWithTrackingField)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The likelihood field's cost in beams: 10 000 clustered particles, one
// thread, 15 to 181 of the scan's 181 beams.
void BM_LikelihoodFieldBeams(benchmark::State& state) {
  localization::LikelihoodFieldParams params;
  params.max_beams = static_cast<int>(state.range(0));
  localization::LikelihoodFieldModel model(params, *big_office());
  const localization::FieldScan scan = model.read(big_office_scan(30.0));
  constexpr std::size_t n = 10000;
  const localization::ParticleSet p = clustered(n);
  std::vector<double> out(n);
  for (auto _ : state) {
    model.log_likelihoods(scan, localization::Field::kDefault, p, 0, n, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetComplexityN(static_cast<benchmark::IterationCount>(scan.beam_count()));
  state.counters["per_particle_beam"] = benchmark::Counter(static_cast<double>(n * scan.beam_count()),
                                                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_LikelihoodFieldBeams)->Arg(15)->Arg(30)->Arg(60)->Arg(120)->Arg(181)->Complexity(benchmark::oN)->Unit(benchmark::kMicrosecond);

void BM_BeamModel(benchmark::State& state) {
  localization::BeamModel model(localization::BeamModelParams{}, big_office(), nullptr);
  const localization::BeamScan scan = model.read(big_office_scan(8.0));
  const localization::ParticleSet p = scattered(*big_office(), kParticles);
  model.prepare(scan, p);  // casts the particles' ray-table rows (not timed)
  std::vector<double> out(kParticles);
  for (auto _ : state) {
    model.log_likelihoods(scan, p, 0, kParticles, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["table_MB"] = static_cast<double>(model.table()->memory_bytes()) / (1024.0 * 1024.0);
  state.counters["table_angles"] = model.table()->angles();
  // One expected-range lookup per particle-beam.
  state.counters["casts_per_s"] = benchmark::Counter(static_cast<double>(kParticles * scan.beam_count()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BeamModel)->Unit(benchmark::kMillisecond)->UseRealTime();

// BM_BeamModel as Mcl weighs (log_likelihoods of the whole set), the
// particles' rows cast but the table not complete, so the pre-pass still
// finds each particle's row first (and the weighing reads the rows found).
void BM_BeamModelWithPrePass(benchmark::State& state) {
  localization::BeamModel model(localization::BeamModelParams{}, big_office(), nullptr);
  const localization::BeamScan scan = model.read(big_office_scan(8.0));
  const localization::ParticleSet p = scattered(*big_office(), kParticles);
  std::vector<double> out(kParticles);
  model.log_likelihoods(scan, p, out.data());  // casts the particles' rows (not timed)
  for (auto _ : state) {
    model.log_likelihoods(scan, p, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["rows_cast"] = static_cast<double>(model.table()->filled_rows());
  state.counters["rows_of_table"] = static_cast<double>(model.table()->rows());
}
BENCHMARK(BM_BeamModelWithPrePass)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole table (every row cast up front, as before the lazy fill).
void BM_RayTableBuild(benchmark::State& state) {
  localization::ThreadPool pool(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    localization::RayTable t(*big_office(), 8.0, 360, 200.0 * 1024 * 1024);
    t.fill_all(&pool);
    benchmark::DoNotOptimize(t.angles());
  }
}
BENCHMARK(BM_RayTableBuild)->Arg(2)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The table of scenarios/office_global.yaml's beam localizer (the default
// 20 m x 12 m office, 8 m laser, 360 directions) on one thread: CPU time.
// Setup: what the beam model's first read does (index, distance field,
// the caster's copy of the grid), casting nothing.
void BM_RayTableOfficeSetup(benchmark::State& state) {
  const auto grid = localization_test::office_grid();
  for (auto _ : state) {
    localization::RayTable t(*grid, 8.0, 360, 200.0 * 1024 * 1024);
    benchmark::DoNotOptimize(t.angles());
  }
}
BENCHMARK(BM_RayTableOfficeSetup)->Unit(benchmark::kMillisecond);

// Every row (fill_all): the full table, the figure of before the lazy fill.
void BM_RayTableOffice(benchmark::State& state) {
  const auto grid = localization_test::office_grid();
  for (auto _ : state) {
    localization::RayTable t(*grid, 8.0, 360, 200.0 * 1024 * 1024);
    t.fill_all(nullptr);
    benchmark::DoNotOptimize(t.angles());
  }
}
BENCHMARK(BM_RayTableOffice)->Iterations(3)->Unit(benchmark::kMillisecond);

// The same with cast_block's path forced (world::RayCaster::Instructions:
// 1 AVX-512, 2 AVX2, 3 baseline; one the CPU lacks runs the baseline, and
// the label says so).
void BM_RayTableOfficeOn(benchmark::State& state) {
  using Instructions = world::RayCaster::Instructions;
  const auto instructions = static_cast<Instructions>(state.range(0));
  const char* names[] = {"best", "AVX-512", "AVX2", "baseline"};
  state.SetLabel(std::string(names[state.range(0)]) +
                 (world::RayCaster::has(instructions) ? "" : " (not on this CPU: baseline)"));
  const auto grid = localization_test::office_grid();
  for (auto _ : state) {
    localization::RayTable t(*grid, 8.0, 360, 200.0 * 1024 * 1024);
    t.fill_all(nullptr, instructions);
    benchmark::DoNotOptimize(t.angles());
  }
}
BENCHMARK(BM_RayTableOfficeOn)->DenseRange(1, 3)->Iterations(3)->Unit(benchmark::kMillisecond);

// A global localization's first update in that office: setup, then the rows
// of n particles uniform over the free cells (Mcl's global start; 20000 is
// max_particles' default), on one thread: what the table costs a run before
// its first weights. Later updates cast only the cells particles newly enter.
void BM_RayTableGlobalFirstUpdate(benchmark::State& state) {
  const auto grid = localization_test::office_grid();
  const localization::ParticleSet p = scattered(*grid, static_cast<std::size_t>(state.range(0)));
  std::size_t filled = 0, rows = 0;
  for (auto _ : state) {
    localization::RayTable t(*grid, 8.0, 360, 200.0 * 1024 * 1024);
    std::vector<std::int32_t> needed(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const world::CellIndex c = grid->cell_of({p.x[i], p.y[i]});
      needed[i] = t.row_of(c.col, c.row);
    }
    t.fill(needed, nullptr);
    filled = t.filled_rows();
    rows = t.rows();
  }
  state.counters["rows_cast"] = static_cast<double>(filled);
  state.counters["rows_of_table"] = static_cast<double>(rows);
}
BENCHMARK(BM_RayTableGlobalFirstUpdate)->Arg(2000)->Arg(5000)->Arg(20000)->Unit(benchmark::kMillisecond);

// The same through the beam model (read, prepare, weights) as Mcl's
// first update runs it; the rows are cast on every core, so wall time.
void BM_BeamModelGlobalFirstUpdate(benchmark::State& state) {
  const auto grid = localization_test::office_grid();
  localization_test::OfficeDriver d(grid, localization_test::office_loop(), 0, {}, 2);
  d.step();
  const world::LaserScan scan = d.scan();
  const localization::ParticleSet p = scattered(*grid, static_cast<std::size_t>(state.range(0)));
  std::vector<double> out(p.size());
  for (auto _ : state) {
    localization::BeamModel model(localization::BeamModelParams{}, grid, nullptr);
    const localization::BeamScan b = model.read(scan);
    model.prepare(b, p);
    model.log_likelihoods(b, p, 0, p.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_BeamModelGlobalFirstUpdate)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();

// A beam-model global localization in that office, as office_global.yaml's
// beam localizer (defaults: KLD, up to 20000 particles, recovery), 1 filter
// thread, 30 s of driving at 10 Hz: process CPU time of all threads (the
// rows are cast on every core) and the table's share (setup_s, wall).
void BM_BeamGlobalRun(benchmark::State& state) {
  const auto grid = localization_test::office_grid();
  for (auto _ : state) {
    localization::MclConfig c;
    c.laser_model = "beam";
    localization::Mcl mcl(c, grid, 1);
    localization_test::OfficeDriver driver(grid, localization_test::office_loop(), 0, {}, 1);
    const double cpu0 = process_cpu_seconds();
    mcl.initialize_global();
    for (int k = 0; k < 300; ++k) {
      driver.step();
      mcl.on_odometry(driver.odometry());
      benchmark::DoNotOptimize(mcl.on_laser(driver.scan()));
    }
    state.counters["process_cpu_s"] = process_cpu_seconds() - cpu0;
    state.counters["setup_s"] = mcl.setup_seconds();
  }
}
BENCHMARK(BM_BeamGlobalRun)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The normal samplers, in ns per normal (the motion model draws three per
// particle per update).
template <double (*sampler)(std::mt19937_64&)>
void normal_sampler(benchmark::State& state) {
  std::mt19937_64 rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(sampler(rng));
}
void BM_NormalPolar(benchmark::State& state) { normal_sampler<world::standard_normal>(state); }
void BM_NormalZiggurat(benchmark::State& state) { normal_sampler<world::standard_normal_ziggurat>(state); }
BENCHMARK(BM_NormalPolar);
BENCHMARK(BM_NormalZiggurat);
// The motion model's way: 768 at a time (256 particles) from the filter's engine.
void BM_NormalZigguratBatch(benchmark::State& state) {
  world::Mt19937_64 rng(1);
  std::vector<double> out(768);
  for (auto _ : state) {
    world::standard_normals_ziggurat(rng, out.data(), out.size());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}
BENCHMARK(BM_NormalZigguratBatch);

// The filter's per-particle sin, cos and exp over 2000 headings or
// log-weights: world/portable_math.h's array forms against glibc's calls.
std::vector<double> bench_angles(std::size_t n) {
  std::mt19937_64 rng(5);
  std::vector<double> x(n);
  for (double& v : x) v = (world::uniform01(rng) - 0.5) * 2.0 * M_PI;
  return x;
}
void BM_SinCosLibm(benchmark::State& state) {
  const std::vector<double> x = bench_angles(2000);
  std::vector<double> s(x.size()), c(x.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double v = x[i];
      const double cv = std::cos(v), sv = std::sin(v);
      c[i] = cv;
      s[i] = sv;
    }
    benchmark::DoNotOptimize(s.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(x.size()));
}
void BM_SinCosPortable(benchmark::State& state) {
  const std::vector<double> x = bench_angles(2000);
  std::vector<double> s(x.size()), c(x.size());
  for (auto _ : state) {
    world::portable_sincos(x.data(), x.size(), s.data(), c.data());
    benchmark::DoNotOptimize(s.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(x.size()));
}
void BM_ExpLibm(benchmark::State& state) {
  std::vector<double> x = bench_angles(2000), e(x.size());
  for (double& v : x) v *= 10.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < x.size(); ++i) e[i] = std::exp(x[i]);
    benchmark::DoNotOptimize(e.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(x.size()));
}
void BM_ExpPortable(benchmark::State& state) {
  std::vector<double> x = bench_angles(2000), e(x.size());
  for (double& v : x) v *= 10.0;
  for (auto _ : state) {
    world::portable_exp(x.data(), x.size(), e.data());
    benchmark::DoNotOptimize(e.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(x.size()));
}
BENCHMARK(BM_SinCosLibm);
BENCHMARK(BM_SinCosPortable);
BENCHMARK(BM_ExpLibm);
BENCHMARK(BM_ExpPortable);

// The estimate's grouping of the particles into clusters (every filter
// update's, for the estimate and the check of one compact hypothesis):
// tracking (2000 around one pose) and global (20 000 over the office).
void BM_ClusterMembers(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const localization::ParticleSet p = state.range(1) ? scattered(*big_office(), n) : clustered(n);
  const localization::MclConfig c;
  for (auto _ : state)
    benchmark::DoNotOptimize(localization::cluster_members(p, c.cluster_bin_size_xy, c.cluster_bin_size_theta));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_ClusterMembers)->Args({2000, 0})->Args({20000, 1})->Unit(benchmark::kMicrosecond);

// Each cluster's weighted mean and covariance from the grouping.
void BM_EstimateFromClusters(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const localization::ParticleSet p = state.range(1) ? scattered(*big_office(), n) : clustered(n);
  const localization::MclConfig c;
  const localization::ClusterMembers members = localization::cluster_members(p, c.cluster_bin_size_xy, c.cluster_bin_size_theta);
  const localization::Headings headings = localization::headings_of(p);
  const std::vector<double> weights = p.weights();
  for (auto _ : state) benchmark::DoNotOptimize(localization::estimate_from_clusters(p, members, &headings, &weights));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_EstimateFromClusters)->Args({2000, 0})->Args({20000, 1})->Unit(benchmark::kMicrosecond);

// Motion + likelihood-field sensor update + low-variance resampling at a
// fixed count (KLD off), tracking in the default office; and the same without the odometry check (issue 16; on by default). The 50
// recorded steps wrap around: once in 50 updates the odometry jumps back
// 1.5 m, which the check searches.
void whole_update(benchmark::State& state, bool odometry_check) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  localization::MclConfig c;
  c.odometry_check.enabled = odometry_check;
  c.kld.enabled = false;
  c.min_particles = c.max_particles = n;
  c.update_min_d = 0.0;
  const auto grid = localization_test::office_grid();
  localization::Mcl mcl(c, grid, 1);
  localization_test::OfficeDriver driver(grid, localization_test::office_loop(), 0, {}, 2);
  mcl.initialize_gaussian(driver.truth(), Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  std::vector<world::OdometryReading> odometry;
  std::vector<world::LaserScan> scans;
  for (int k = 0; k < 50; ++k) {
    driver.step();
    odometry.push_back(driver.odometry());
    scans.push_back(driver.scan());
  }
  std::size_t k = 0;
  for (auto _ : state) {
    mcl.on_odometry(odometry[k % 50]);
    benchmark::DoNotOptimize(mcl.on_laser(scans[k % 50]));
    ++k;
  }
  state.SetComplexityN(static_cast<benchmark::IterationCount>(n));
}
void BM_WholeUpdate(benchmark::State& state) { whole_update(state, true); }
void BM_WholeUpdateWithoutOdometryCheck(benchmark::State& state) { whole_update(state, false); }
// 2000 and 5000: the counts of issue 17's targets (0.25 and 0.6 ms).
BENCHMARK(BM_WholeUpdate)
    ->Arg(1000)
    ->Arg(2000)
    ->Arg(5000)
    ->Arg(10000)
    ->Arg(100000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeUpdateWithoutOdometryCheck)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);

// Camera updates on the 30 m office, n particles scattered over it (global
// localization: scattered reads), every particle in one of two views.
localization::MclConfig fixed_count(std::size_t n) {
  localization::MclConfig c;
  c.kld.enabled = false;
  c.min_particles = c.max_particles = n;
  return c;
}

// Four cameras, each seeing one quadrant of the office (15 m x 15 m, 90 KB
// of raster each): every particle is in exactly one view, so applying them
// in turn keeps the weights bounded however long the loop runs.
std::vector<world::VisibilityRaster> quadrant_views() {
  world::VisibilityRasterParams p;
  p.detection_rate = 0.995;
  std::vector<world::VisibilityRaster> views;
  for (int q = 0; q < 4; ++q) {
    const double x0 = q % 2 ? 15.0 : -1.0, y0 = q / 2 ? 15.0 : -1.0, x1 = q % 2 ? 31.0 : 15.0, y1 = q / 2 ? 31.0 : 15.0;
    views.emplace_back("q" + std::to_string(q), std::vector<world::VisibilityRaster::Ring>{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}},
                       std::vector<world::VisibilityRaster::Ring>{}, *big_office(), p);
  }
  return views;
}

benchmark::Counter per_particle(std::size_t n) {
  // Shown in seconds per particle: "3.1n" reads 3.1 ns.
  return benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The filter's call: lookups at the latency-corrected poses plus the
// normalisation. Arg 1: cameras per call (1: one apply_negative_detection per
// frame; 4: apply_negative_detections of four frames with one stamp).
void BM_NegativeDetection(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const std::size_t cameras = static_cast<std::size_t>(state.range(1));
  localization::Mcl mcl(fixed_count(n), big_office(), 1);
  mcl.initialize_global();
  mcl.on_odometry({0.0, world::Pose2(0, 0, 0)});
  mcl.on_odometry({0.1, world::Pose2(0.03, 0, 0.01)});
  const std::vector<world::VisibilityRaster> views = quadrant_views();
  const std::vector<const world::VisibilityRaster*> all{&views[0], &views[1], &views[2], &views[3]};
  std::size_t k = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(cameras == 1 ? mcl.apply_negative_detection(views[k++ % 4], 0.05)
                                          : mcl.apply_negative_detections(all, 0.05));
  state.counters["per_particle_camera"] = per_particle(n * cameras);
}
BENCHMARK(BM_NegativeDetection)->ArgsProduct({{2000, 20000, 100000}, {1, 4}})->Unit(benchmark::kMicrosecond);

// The raster lookup alone.
void BM_NegativeDetectionLookup(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const localization::ParticleSet p = scattered(*big_office(), n);
  const std::vector<world::VisibilityRaster> views = quadrant_views();
  const world::VisibilityRaster::Lookup view = views[0].lookup();
  std::vector<double> out(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = view.log_factors[view.code_at(p.x[i], p.y[i])];
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["per_particle"] = per_particle(n);
}
BENCHMARK(BM_NegativeDetectionLookup)->Arg(2000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void BM_PositiveDetection(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  localization::Mcl mcl(fixed_count(n), big_office(), 1);
  mcl.initialize_global();
  const localization::DetectionModel model({}, *big_office());
  // Two detections far apart in turn: the weights stay bounded.
  const localization::DetectionObservation a{0.0, "west", {8.0, 13.5}, Eigen::Matrix2d::Identity() * 0.0225};
  const localization::DetectionObservation b{0.0, "east", {20.0, 13.5}, Eigen::Matrix2d::Identity() * 0.0225};
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mcl.apply_detection(model, k++ % 2 ? a : b));
  state.counters["per_particle"] = per_particle(n);
}
BENCHMARK(BM_PositiveDetection)->Arg(2000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMicrosecond);

// The laser update at the same counts: 60 beams of the likelihood field, 1 thread.
void BM_LaserPerParticle(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  localization::LikelihoodFieldModel model(localization::LikelihoodFieldParams{}, *big_office());
  const localization::FieldScan scan = model.read(big_office_scan(30.0));
  const localization::ParticleSet p = scattered(*big_office(), n);
  std::vector<double> out(n);
  for (auto _ : state) {
    model.log_likelihoods(scan, localization::Field::kDefault, p, 0, n, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["per_particle"] = per_particle(n);
}
BENCHMARK(BM_LaserPerParticle)->Arg(2000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

// A team member's detection (issue 28's bound: at most 1 ms at 2,000
// particles on each side): the detector's density tree built from its
// particles, then the detected robot's 2,000 particles weighed by it.
// Arg 1: 0 the detector tracks (0.3 m, 0.1 rad), 1 it is global.
void BM_RobotDetection(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  localization::Mcl detector(fixed_count(n), big_office(), 1), detected(fixed_count(n), big_office(), 2);
  if (state.range(1)) {
    detector.initialize_global();
  } else {
    const Eigen::Vector3d sd(0.3, 0.3, 0.1);
    detector.initialize_gaussian({10.0, 13.5, 0.0}, sd.cwiseProduct(sd).asDiagonal());
  }
  detected.initialize_global();
  detector.on_odometry({0.0, world::Pose2(0, 0, 0)});
  detected.on_odometry({0.0, world::Pose2(0, 0, 0)});
  localization::RelativeObservation seen;
  seen.position = {2.0, 0.3};
  seen.covariance = Eigen::Vector2d(0.04, 0.01).asDiagonal();
  const double free_area = static_cast<double>(big_office()->count(world::OccupancyGrid::kFree)) *
                           big_office()->resolution() * big_office()->resolution();
  for (auto _ : state) {
    auto density = std::make_shared<const localization::TeamDensity>(localization::TeamDensity::of_detected(
        detector.particles(), world::Pose2(), seen, 1.0 / free_area));
    benchmark::DoNotOptimize(detected.weigh(localization::RobotDetection{0.0, density}));
  }
}
BENCHMARK(BM_RobotDetection)->ArgsProduct({{2000}, {0, 1}})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
