#include "world/ray_cast.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
#include <cstdio>
#include <cstring>
#include <utility>
#include <stdexcept>

#include "world/generators.h"

using world::OccupancyGrid;

namespace {

// world::cast_ray_along before world::RayCaster (commit 274c3fc), kept
// verbatim as the reference the caster must match to the last bit.
using world::DistanceField;
std::optional<double> reference_cast_ray_along(const OccupancyGrid& g, const Eigen::Vector2d& origin, double dx, double dy,
                                     double max_range, const DistanceField* clearance) {
  if (clearance && (clearance->width() != g.width() || clearance->height() != g.height() ||
                    clearance->resolution() != g.resolution() || clearance->origin() != g.origin()))
    throw std::invalid_argument("cast_ray: the clearance field was not built from this grid");
  const double res = g.resolution();
  // Position in cell units.
  const double px = (origin.x() - g.origin().x()) / res, py = (origin.y() - g.origin().y()) / res;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_c = dx > 0 ? 1 : -1, step_r = dy > 0 ? 1 : -1;
  const double t_delta_c = dx != 0 ? std::abs(1.0 / dx) : inf, t_delta_r = dy != 0 ? std::abs(1.0 / dy) : inf;
  const double t_limit = max_range / res;
  const double inverse_res = 1.0 / res;
  const std::vector<std::int8_t>& cells = g.cells();
  const int w = g.width();

  double t = 0.0;  // ray parameter in cells at which the current cell is entered (or jumped into)
  int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
  double t_max_c, t_max_r;  // parameters at which the ray crosses the next column / row boundary
  auto boundaries = [&] {
    const double x = px + t * dx, y = py + t * dy;
    t_max_c = dx > 0 ? t + (col + 1 - x) * t_delta_c : (dx < 0 ? t + (x - col) * t_delta_c : inf);
    t_max_r = dy > 0 ? t + (row + 1 - y) * t_delta_r : (dy < 0 ? t + (y - row) * t_delta_r : inf);
  };
  boundaries();
  while (t <= t_limit) {
    if (!g.in_bounds(col, row)) return std::nullopt;
    const std::size_t i = static_cast<std::size_t>(row) * w + col;
    if (cells[i] == OccupancyGrid::kOccupied) return t * res;
    if (clearance) {
      // Occupied cell centres are >= this many cells from this cell's centre,
      // so none comes within that minus sqrt(2) of any point in it.
      const double cells_clear = clearance->data()[i] * inverse_res;
      if (cells_clear >= 3.0) {
        t += cells_clear - 1.5;
        col = static_cast<int>(std::floor(px + t * dx));
        row = static_cast<int>(std::floor(py + t * dy));
        boundaries();
        continue;
      }
    }
    if (t_max_c < t_max_r) {
      t = t_max_c;
      t_max_c += t_delta_c;
      col += step_c;
    } else {
      t = t_max_r;
      t_max_r += t_delta_r;
      row += step_r;
    }
  }
  return std::nullopt;
}

// Bit for bit: the same optional and, when present, the same double.
::testing::AssertionResult same_bits(const std::optional<double>& got, const std::optional<double>& want) {
  if (got.has_value() != want.has_value()) return ::testing::AssertionFailure() << "hit differs";
  if (got && std::memcmp(&*got, &*want, sizeof(double)) != 0)
    return ::testing::AssertionFailure() << std::hexfloat << *got << " vs reference " << *want;
  return ::testing::AssertionSuccess();
}

}  // namespace

TEST(RayCast, RobotFacingAWallFourMetresAwayReadsFour) {
  world::WorldGeometry w;
  w.boxes.push_back({{0.5, 0.0}, {1.0, 4.0}, 0.0, 2.0, {}});  // face at x = 0
  const OccupancyGrid g = world::rasterize(w, {0.05, 5.0, false});
  const auto r = world::cast_ray(g, {-4.0, 0.0}, 0.0, 8.0);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(*r, 4.0, 1e-6);
}

TEST(RayCast, FiveByFiveByHand) {
  OccupancyGrid g(5, 5, 1.0, {0, 0}, OccupancyGrid::kFree);
  for (int r = 0; r < 5; ++r) g.set(4, r, OccupancyGrid::kOccupied);  // east column
  EXPECT_NEAR(*world::cast_ray(g, {0.5, 0.5}, 0.0, 10.0), 3.5, 1e-12);
  // 45 degrees from (0.5, 0.5): enters column 4 at x = 4, travelled 3.5 * sqrt(2).
  EXPECT_NEAR(*world::cast_ray(g, {0.5, 0.5}, M_PI / 4, 10.0), 3.5 * std::sqrt(2.0), 1e-9);
  EXPECT_FALSE(world::cast_ray(g, {0.5, 0.5}, M_PI, 10.0).has_value());  // leaves the grid
  EXPECT_FALSE(world::cast_ray(g, {0.5, 0.5}, 0.0, 3.0).has_value());    // beyond max range
  EXPECT_DOUBLE_EQ(*world::cast_ray(g, {4.5, 2.5}, 0.0, 10.0), 0.0);     // starts inside
  EXPECT_NEAR(*world::cast_ray(g, {2.5, 4.5}, -M_PI / 2 + M_PI / 2, 10.0), 1.5, 1e-12);
}

TEST(RayCast, AxisAlignedRaysDoNotDivideByZero) {
  OccupancyGrid g(5, 5, 1.0, {0, 0}, OccupancyGrid::kFree);
  g.set(2, 4, OccupancyGrid::kOccupied);
  EXPECT_NEAR(*world::cast_ray(g, {2.5, 0.5}, M_PI / 2, 10.0), 3.5, 1e-12);
}

TEST(RayCast, InsideTheCorridorBothWaysAgree) {
  world::CorridorParams p;
  p.length = 10.0;
  p.width = 2.0;
  const OccupancyGrid g = world::rasterize(world::make_corridor(p));
  // Walls 0.1 thick centred on y = +-1: inner faces at +-0.95.
  EXPECT_NEAR(*world::cast_ray(g, {0.0, 0.0}, M_PI / 2, 8.0), 0.95, 0.05 + 1e-9);
  EXPECT_NEAR(*world::cast_ray(g, {0.0, 0.0}, -M_PI / 2, 8.0), 0.95, 0.05 + 1e-9);
  EXPECT_NEAR(*world::cast_ray(g, {0.0, 0.0}, 0.0, 8.0), 4.95, 0.05 + 1e-9);
}

TEST(RayCast, AClearanceFieldOfAnotherGridIsRefused) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const OccupancyGrid other(10, 10, 0.05, {0.0, 0.0});
  const world::DistanceField wrong(other, 8.0);
  EXPECT_THROW(world::cast_ray(g, {1.0, 5.0}, 0.0, 8.0, &wrong), std::invalid_argument);
}

TEST(RayCast, ClearanceJumpsGiveTheSameAnswerOnTheOffice) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const world::DistanceField clearance(g, 8.0);
  int compared = 0, jumped_far = 0;
  for (int row = 2; row < g.height(); row += 7)
    for (int col = 3; col < g.width(); col += 11) {
      if (!g.is_free(g.cell_center(col, row))) continue;
      for (int a = 0; a < 72; ++a) {
        const double angle = a * M_PI / 36.0 + 0.013;
        const auto plain = world::cast_ray(g, g.cell_center(col, row), angle, 8.0);
        const auto fast = world::cast_ray(g, g.cell_center(col, row), angle, 8.0, &clearance);
        ASSERT_EQ(plain.has_value(), fast.has_value()) << col << "," << row << " angle " << angle;
        if (plain) {
          ASSERT_NEAR(*plain, *fast, 1e-9) << col << "," << row << " angle " << angle;  // rounding of the jump only
          jumped_far += *plain > 3.0;
        }
        ++compared;
      }
    }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(jumped_far, 500);  // many rays cross open space longer than 3 m
}

// RayCaster, cast_ray_along and cast_ray against the old loop, bit for bit,
// with and without the field, from cell centres and off-centre points, on
// the office (walls, doors, rays leaving the grid) at several ranges.
TEST(RayCaster, SameBitsAsTheOldCastOnTheOffice) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const world::DistanceField clearance(g, 8.0);
  const world::RayCaster plain(g), fast(g, &clearance);
  int compared = 0;
  for (int row = 1; row < g.height(); row += 5)
    for (int col = 2; col < g.width(); col += 7)
      for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.013, -0.021)}) {
        const Eigen::Vector2d p = g.cell_center(col, row) + offset;
        for (int a = 0; a < 64; ++a) {
          const double dx = std::cos(2.0 * M_PI * a / 64), dy = std::sin(2.0 * M_PI * a / 64);
          const world::RayCaster::Direction d(dx, dy);
          for (double range : {0.7, 8.0, 40.0}) {
            ASSERT_TRUE(same_bits(fast.cast(p, d, range), reference_cast_ray_along(g, p, dx, dy, range, &clearance)))
                << col << "," << row << " direction " << a << " range " << range;
            ASSERT_TRUE(same_bits(plain.cast(p, d, range), reference_cast_ray_along(g, p, dx, dy, range, nullptr)));
            ASSERT_TRUE(same_bits(world::cast_ray_along(g, p, dx, dy, range, &clearance),
                                  reference_cast_ray_along(g, p, dx, dy, range, &clearance)));
            ASSERT_TRUE(same_bits(world::cast_ray_along(g, p, dx, dy, range),
                                  reference_cast_ray_along(g, p, dx, dy, range, nullptr)));
            ++compared;
          }
        }
      }
  EXPECT_GT(compared, 100000);
}

// Along the axes (t_delta infinite on one of them) and from outside the grid.
TEST(RayCaster, AxesAndOutsideOriginsMatchTheOldCast) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const world::DistanceField clearance(g, 8.0);
  const world::RayCaster fast(g, &clearance);
  const Eigen::Vector2d inside = g.cell_center(g.width() / 2, g.height() / 2);
  const Eigen::Vector2d outside = g.origin() - Eigen::Vector2d(0.3, 0.3);
  for (const Eigen::Vector2d& p : {inside, outside})
    for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),
                                       Eigen::Vector2d(0, -1)})
      EXPECT_TRUE(same_bits(fast.cast(p, world::RayCaster::Direction(dir.x(), dir.y()), 8.0),
                            reference_cast_ray_along(g, p, dir.x(), dir.y(), 8.0, &clearance)));
  EXPECT_FALSE(fast.cast(outside, world::RayCaster::Direction(1, 0), 8.0).has_value());
}

TEST(RayCaster, FieldOfAnotherGridThrows) {
  const OccupancyGrid g(10, 10, 0.1, Eigen::Vector2d::Zero());
  const OccupancyGrid other(10, 10, 0.1, Eigen::Vector2d(0.5, 0.0));
  const world::DistanceField wrong(other, 1.0);
  EXPECT_THROW(world::RayCaster(g, &wrong), std::invalid_argument);
}

// Owns a copy: the grid may go away.
TEST(RayCaster, OutlivesItsGrid) {
  std::optional<world::RayCaster> caster;
  {
    OccupancyGrid g(10, 1, 0.5, Eigen::Vector2d::Zero());
    g.set(8, 0, OccupancyGrid::kOccupied);
    caster.emplace(g);
  }
  EXPECT_DOUBLE_EQ(*caster->cast(Eigen::Vector2d(0.25, 0.25), world::RayCaster::Direction(1, 0), 10.0), 3.75);
}

// Every cast_block path; one the CPU lacks runs the baseline, and says so.
std::vector<world::RayCaster::Instructions> all_instructions() {
  using Instructions = world::RayCaster::Instructions;
  for (auto [i, name] : {std::pair{Instructions::kAvx512, "AVX-512"}, std::pair{Instructions::kAvx2, "AVX2"}})
    if (!world::RayCaster::has(i)) std::printf("note: no %s on this CPU; its cast_block runs the baseline\n", name);
  return {Instructions::kBest, Instructions::kAvx512, Instructions::kAvx2, Instructions::kBaseline};
}

// cast_block (rays interleaved) against the old loop, bit for bit, in every
// instruction set: blocks of every size up to 9 (fewer rays than lanes, and
// lanes refilled) and one of all the rays (more than the vector kernels
// log between writes), from cell centres and off-centre points all over
// the office, so rays of one block end at different steps.
TEST(RayCaster, CastBlockGivesTheSameBitsAsTheOldCast) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const world::DistanceField clearance(g, 8.0);
  const world::RayCaster fast(g, &clearance);
  std::vector<Eigen::Vector2d> points;
  for (int row = 1; row < g.height(); row += 9)
    for (int col = 2; col < g.width(); col += 13)
      points.push_back(g.cell_center(col, row) + Eigen::Vector2d(0.0, (col % 3) * 0.011));
  std::vector<world::RayCaster::Origin> origins;
  for (const Eigen::Vector2d& p : points) origins.push_back(fast.origin_of(p));
  using Instructions = world::RayCaster::Instructions;
  int compared = 0;
  for (Instructions instructions : all_instructions())
    for (int a = 0; a < 45; ++a) {
      const double dx = std::cos(2.0 * M_PI * a / 45), dy = std::sin(2.0 * M_PI * a / 45);
      const world::RayCaster::Direction d(dx, dy);
      for (std::size_t begin = 0, size = 0; begin < origins.size(); begin += size, size = size % 9 + 1) {
        const std::size_t n = std::min(size, origins.size() - begin);
        std::vector<std::optional<double>> out(n, -1.0);
        fast.cast_block(origins.data() + begin, n, d, 8.0, out.data(), instructions);
        for (std::size_t k = 0; k < n; ++k) {
          ASSERT_TRUE(same_bits(out[k], reference_cast_ray_along(g, points[begin + k], dx, dy, 8.0, &clearance)))
              << "block at " << begin << " of " << n << ", ray " << k << ", direction " << a;
          ++compared;
        }
      }
      for (double range : {0.7, 8.0, 40.0}) {
        std::vector<std::optional<double>> out(origins.size(), -1.0);
        fast.cast_block(origins.data(), origins.size(), d, range, out.data(), instructions);
        for (std::size_t k = 0; k < origins.size(); ++k) {
          ASSERT_TRUE(same_bits(out[k], reference_cast_ray_along(g, points[k], dx, dy, range, &clearance)))
              << "ray " << k << " of all, direction " << a << ", range " << range;
          ++compared;
        }
      }
    }
  EXPECT_GT(compared, 100000);
  fast.cast_block(origins.data(), 0, world::RayCaster::Direction(1, 0), 8.0, nullptr);  // nothing to cast
}

// The axes (t_delta infinite, the boundary's third case), origins outside
// the grid, and no field (no jumps) through cast_block in every instruction
// set.
TEST(RayCaster, CastBlockAxesOutsideOriginsAndNoField) {
  const OccupancyGrid g = world::rasterize(world::make_office());
  const world::DistanceField clearance(g, 8.0);
  const world::RayCaster fast(g, &clearance), plain(g);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 40; ++k)
    points.push_back(g.origin() + Eigen::Vector2d(-0.3 + 0.57 * k, -0.3 + 0.33 * k));  // some outside
  std::vector<world::RayCaster::Origin> origins;
  for (const Eigen::Vector2d& p : points) origins.push_back(fast.origin_of(p));
  using Instructions = world::RayCaster::Instructions;
  int hits = 0, misses = 0;
  for (Instructions instructions : all_instructions())
    for (const Eigen::Vector2d& dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),
                                       Eigen::Vector2d(0, -1), Eigen::Vector2d(0.6, -0.8)})
      for (const world::RayCaster* caster : {&fast, &plain}) {
        const world::DistanceField* field = caster == &fast ? &clearance : nullptr;
        std::vector<std::optional<double>> out(origins.size(), -1.0);
        caster->cast_block(origins.data(), origins.size(), world::RayCaster::Direction(dir.x(), dir.y()), 8.0,
                           out.data(), instructions);
        for (std::size_t k = 0; k < origins.size(); ++k) {
          ASSERT_TRUE(same_bits(out[k], reference_cast_ray_along(g, points[k], dir.x(), dir.y(), 8.0, field)))
              << "ray " << k << " along " << dir.transpose();
          ++(out[k] ? hits : misses);
        }
      }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 20);
}
