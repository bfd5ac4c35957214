// The ray table's entries, bit for bit, against the straightforward loop it
// replaced (one world::cast_ray_along per cell and direction through the
// distance field), on maps that reach the awkward cases: walls at odd
// angles, rays leaving the grid, rays reaching max range, ties at corners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "localization/sensor/ray_table.h"
#include "localization/thread_pool.h"
#include "office_driver.h"
#include "world/distance_field.h"
#include "world/ray_cast.h"

namespace localization {
namespace {

constexpr std::uint64_t kOfficeHash = 0x5a43b9fd3e9deb8aull;  // the old loop's table (commit 0144f7c)

// The RayTable constructor's loop before the fast caster (the reference).
std::vector<std::uint16_t> reference_rows(const world::OccupancyGrid& grid, double max_range, int angles) {
  const world::DistanceField field(grid, max_range);
  std::vector<std::uint16_t> out;
  for (std::size_t i = 0; i < grid.cells().size(); ++i) {
    if (grid.cells()[i] != world::OccupancyGrid::kFree) continue;
    const Eigen::Vector2d c = grid.cell_center(static_cast<int>(i % grid.width()), static_cast<int>(i / grid.width()));
    for (int a = 0; a < angles; ++a) {
      const double range = world::cast_ray_along(grid, c, std::cos(2.0 * M_PI * a / angles),
                                                 std::sin(2.0 * M_PI * a / angles), max_range, &field)
                               .value_or(max_range);
      out.push_back(static_cast<std::uint16_t>(std::lround(std::min(range, max_range) * 1000.0)));
    }
  }
  return out;
}

std::vector<std::uint16_t> table_rows(const world::OccupancyGrid& grid, const RayTable& t) {
  std::vector<std::uint16_t> out;
  for (int r = 0; r < grid.height(); ++r)
    for (int c = 0; c < grid.width(); ++c) {
      const std::int32_t row = t.row_of(c, r);
      if (row < 0) continue;
      out.insert(out.end(), t.row_data(row), t.row_data(row) + t.angles());
    }
  return out;
}

void expect_same(const world::OccupancyGrid& g, double max_range, int angles, int threads) {
  ThreadPool pool(threads);
  RayTable t(g, max_range, angles, 1e9);
  t.fill_all(threads > 1 ? &pool : nullptr);
  ASSERT_EQ(t.angles(), angles);
  const std::vector<std::uint16_t> want = reference_rows(g, max_range, angles), got = table_rows(g, t);
  ASSERT_EQ(got.size(), want.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < want.size(); ++i)
    if (got[i] != want[i] && ++differ <= 5)
      ADD_FAILURE() << "entry " << i << " (cell row " << i / angles << ", direction " << i % angles << "): " << got[i]
                    << " mm, reference " << want[i] << " mm";
  EXPECT_EQ(differ, 0u);
}

// 90 x 70 cells at 0.05 m: an open border on two sides (rays leave the grid),
// walls at odd angles, a thin diagonal, single pillars, an unknown patch.
world::OccupancyGrid odd_map() {
  world::OccupancyGrid g(90, 70, 0.05, Eigen::Vector2d(-1.3, 0.7));
  auto occ = [&](int c, int r) {
    if (g.in_bounds(c, r)) g.set(c, r, world::OccupancyGrid::kOccupied);
  };
  for (int c = 0; c < 90; ++c) occ(c, 0);   // bottom wall; top edge open
  for (int r = 0; r < 70; ++r) occ(89, r);  // right wall; left edge open
  for (int k = 0; k < 60; ++k) occ(10 + k, 12 + (k * 7) / 17);         // shallow slope
  for (int k = 0; k < 40; ++k) occ(20 + (k * 3) / 11, 30 + k);         // steep slope
  for (int k = 0; k < 25; ++k) occ(50 + k, 60 - k);                    // exact diagonal (corner ties)
  for (int r = 40; r < 46; ++r)
    for (int c = 60; c < 64; ++c) occ(c, r);  // a block
  occ(40, 50);
  occ(75, 20);
  occ(33, 5);  // pillars
  for (int r = 50; r < 55; ++r)
    for (int c = 5; c < 10; ++c) g.set(c, r, world::OccupancyGrid::kUnknown);
  return g;
}

TEST(RayTableExact, OddMapMatchesTheReferenceEntryByEntry) {
  const world::OccupancyGrid g = odd_map();
  expect_same(g, 2.0, 360, 1);   // max range reached inside the grid
  expect_same(g, 1.0, 64, 2);    // exact diagonals and axes, 2 threads
  expect_same(g, 6.0, 37, 1);    // longer than the grid: every open ray leaves it
}

TEST(RayTableExact, OfficeMatchesTheReference) {
  const auto g = localization_test::office_grid();
  expect_same(*g, 8.0, 45, 2);
}

std::uint64_t fnv1a(const std::vector<std::uint16_t>& entries) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint16_t v : entries) {
    h = (h ^ (v & 0xff)) * 1099511628211ull;
    h = (h ^ (v >> 8)) * 1099511628211ull;
  }
  return h;
}

// Fills `t` lazily as a run would: batches of random rows (repeats, cells
// that are not free, rows already cast), each batch on another thread
// count, then whatever is left.
void fill_in_random_batches(RayTable& t, const world::OccupancyGrid& g, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> col(0, g.width() - 1), row(0, g.height() - 1);
  ThreadPool two(2), three(3);
  ThreadPool* pools[] = {nullptr, &two, &three};
  for (int batch = 0; batch < 6; ++batch) {
    std::vector<std::int32_t> rows;
    for (int k = 0; k < (batch % 2 == 0 ? 40 : 3000); ++k) rows.push_back(t.row_of(col(rng), row(rng)));
    rows.push_back(-1);
    if (!rows.empty()) rows.push_back(rows.front());
    t.fill(rows, pools[batch % 3]);
  }
  ASSERT_GT(t.filled_rows(), 0u);
  ASSERT_LT(t.filled_rows(), t.rows());
  t.fill_all(&two);
  ASSERT_EQ(t.filled_rows(), t.rows());
}

// FNV-1a over the office's table at the scenario's settings (8 m, 360
// directions), reported so a change of any entry shows; the value is the one
// the old loop gives (printed, and checked here): filled at once, and
// filled lazily in random batches on 1, 2 and 3 threads.
TEST(RayTableExact, OfficeTableHash) {
  const auto g = localization_test::office_grid();
  ThreadPool pool(2);
  RayTable t(*g, 8.0, 360, 200.0 * 1024 * 1024);
  t.fill_all(&pool);
  const std::uint64_t h = fnv1a(table_rows(*g, t));
  std::printf("office ray table: %d directions, hash %016llx\n", t.angles(), static_cast<unsigned long long>(h));
  EXPECT_EQ(h, kOfficeHash);

  RayTable lazy(*g, 8.0, 360, 200.0 * 1024 * 1024);
  fill_in_random_batches(lazy, *g, 3);
  EXPECT_EQ(fnv1a(table_rows(*g, lazy)), kOfficeHash);
}

// The same hash with each of cast_block's other paths forced (kBest, above,
// is AVX-512 or AVX2 where the CPU has it); one the CPU lacks is skipped.
TEST(RayTableExact, OfficeTableHashOnEveryPath) {
  using Instructions = world::RayCaster::Instructions;
  const auto g = localization_test::office_grid();
  ThreadPool pool(2);
  for (auto [instructions, name] : {std::pair{Instructions::kAvx512, "AVX-512"}, std::pair{Instructions::kAvx2, "AVX2"},
                                    std::pair{Instructions::kBaseline, "baseline"}}) {
    if (!world::RayCaster::has(instructions)) {
      std::printf("note: no %s on this CPU; not checked\n", name);
      continue;
    }
    if (instructions == world::RayCaster::best()) continue;  // OfficeTableHash's
    RayTable t(*g, 8.0, 360, 200.0 * 1024 * 1024);
    t.fill_all(&pool, instructions);
    EXPECT_EQ(fnv1a(table_rows(*g, t)), kOfficeHash) << name;
  }
}

// Lazy rows equal eager rows entry by entry, on the odd map: after each
// batch every filled row already reads its final entries.
TEST(RayTableExact, LazyRowsEqualEagerRows) {
  const world::OccupancyGrid g = odd_map();
  RayTable eager(g, 2.0, 360, 1e9);
  eager.fill_all(nullptr);
  RayTable lazy(g, 2.0, 360, 1e9);
  EXPECT_EQ(lazy.filled_rows(), 0u);
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> col(0, g.width() - 1), row(0, g.height() - 1);
  ThreadPool two(2);
  for (int batch = 0; batch < 4; ++batch) {
    std::vector<std::int32_t> rows;
    for (int k = 0; k < 500; ++k) rows.push_back(lazy.row_of(col(rng), row(rng)));
    lazy.fill(rows, batch % 2 ? &two : nullptr);
    std::size_t filled = 0;
    for (std::int32_t r = 0; r < static_cast<std::int32_t>(lazy.rows()); ++r) {
      if (!lazy.filled(r)) continue;
      ++filled;
      for (int a = 0; a < lazy.angles(); ++a) ASSERT_EQ(lazy.row_data(r)[a], eager.row_data(r)[a]) << "row " << r << " direction " << a;
    }
    EXPECT_EQ(filled, lazy.filled_rows());
  }
  EXPECT_LT(lazy.filled_rows(), lazy.rows());
}

// The constructor casts nothing; fill_all casts every row once.
TEST(RayTableExact, ConstructorCastsNothing) {
  const world::OccupancyGrid g = odd_map();
  RayTable t(g, 2.0, 64, 1e9);
  EXPECT_EQ(t.filled_rows(), 0u);
  EXPECT_FALSE(t.filled(0));
  t.fill({0, 0, -1}, nullptr);
  EXPECT_TRUE(t.filled(0));
  EXPECT_EQ(t.filled_rows(), 1u);
  t.fill_all(nullptr);
  EXPECT_EQ(t.filled_rows(), t.rows());
  t.fill_all(nullptr);  // nothing left: a no-op
  EXPECT_EQ(t.filled_rows(), t.rows());
}

}  // namespace
}  // namespace localization
