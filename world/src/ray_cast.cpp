#include "world/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "ray_cast_simd.h"
#include "world/cpu_features.h"

namespace world {

namespace {

void check_field(const OccupancyGrid& g, const DistanceField* clearance) {
  if (clearance && (clearance->width() != g.width() || clearance->height() != g.height() ||
                    clearance->resolution() != g.resolution() || clearance->origin() != g.origin()))
    throw std::invalid_argument("cast_ray: the clearance field was not built from this grid");
}

// The one traversal behind cast_ray, cast_ray_along, RayCaster::cast and
// RayCaster::cast_block: one ray's state, stepped a cell (or a jump) at a
// time. inverse_res: 1 / res; t_limit: the maximum range in cells
// (max_range / res). `cell(i)` reads cell i: negative when occupied, else
// its clearance in metres (0 when there is no field, so no jump).
struct Ray {
  double px, py, dx, dy, t_delta_c, t_delta_r, t_limit;
  int step_c, step_r;
  double t;                 // ray parameter in cells at which the current cell is entered (or jumped into)
  double t_max_c, t_max_r;  // parameters at which the ray crosses the next column / row boundary
  int col, row;

  void start(const RayCaster::Origin& o, const RayCaster::Direction& d, double limit) {
    px = o.px;
    py = o.py;
    dx = d.dx;
    dy = d.dy;
    t_delta_c = d.t_delta_c;
    t_delta_r = d.t_delta_r;
    step_c = d.step_c;
    step_r = d.step_r;
    t_limit = limit;
    t = 0.0;
    col = o.col;
    row = o.row;
    boundaries();
  }
  // (t_delta is inf along an axis, so the third case reads inf.)
  void boundaries() {
    const double x = px + t * dx, y = py + t * dy;
    t_max_c = dx > 0 ? t + (col + 1 - x) * t_delta_c : (dx < 0 ? t + (x - col) * t_delta_c : t_delta_c);
    t_max_r = dy > 0 ? t + (row + 1 - y) * t_delta_r : (dy < 0 ? t + (y - row) * t_delta_r : t_delta_r);
  }
  // False while the ray goes on; true once it has ended, with `hit` set
  // (nothing: it left the grid or passed t_limit).
  template <class Cell>
  bool step(int w, int h, double res, double inverse_res, const Cell& cell, std::optional<double>& hit) {
    if (!(t <= t_limit)) {
      hit = std::nullopt;
      return true;
    }
    // One unsigned compare per axis: a negative index wraps to a large one.
    if (static_cast<unsigned>(col) >= static_cast<unsigned>(w) || static_cast<unsigned>(row) >= static_cast<unsigned>(h)) {
      hit = std::nullopt;
      return true;
    }
    const float v = cell(static_cast<std::size_t>(row) * w + col);
    if (v < 0.0f) {
      hit = t * res;
      return true;
    }
    // Occupied cell centres are >= this many cells from this cell's centre,
    // so none comes within that minus sqrt(2) of any point in it.
    const double cells_clear = v * inverse_res;
    if (cells_clear >= 3.0) {
      t += cells_clear - 1.5;
      col = static_cast<int>(std::floor(px + t * dx));
      row = static_cast<int>(std::floor(py + t * dy));
      boundaries();
      return false;
    }
    // Branch-free: which boundary comes first is data-dependent and
    // mispredicts often.
    const bool along_c = t_max_c < t_max_r;
    t = along_c ? t_max_c : t_max_r;
    t_max_c = along_c ? t_max_c + t_delta_c : t_max_c;
    t_max_r = along_c ? t_max_r : t_max_r + t_delta_r;
    col += along_c ? step_c : 0;
    row += along_c ? 0 : step_r;
    return false;
  }
};

template <class Cell>
std::optional<double> traverse(int w, int h, double res, double inverse_res, const RayCaster::Origin& o,
                               const RayCaster::Direction& d, double t_limit, const Cell& cell) {
  Ray r;
  r.start(o, d, t_limit);
  std::optional<double> hit;
  while (!r.step(w, h, res, inverse_res, cell, hit)) {
  }
  return hit;
}


}  // namespace

RayCaster::Direction::Direction(double dx_, double dy_) : dx(dx_), dy(dy_) {
  const double inf = std::numeric_limits<double>::infinity();
  step_c = dx > 0 ? 1 : -1;
  step_r = dy > 0 ? 1 : -1;
  t_delta_c = dx != 0 ? std::abs(1.0 / dx) : inf;
  t_delta_r = dy != 0 ? std::abs(1.0 / dy) : inf;
}

RayCaster::RayCaster(const OccupancyGrid& g, const DistanceField* clearance)
    : width_(g.width()),
      height_(g.height()),
      resolution_(g.resolution()),
      inverse_resolution_(1.0 / g.resolution()),
      origin_(g.origin()) {
  check_field(g, clearance);
  cells_.resize(g.cells().size());
  for (std::size_t i = 0; i < cells_.size(); ++i)
    cells_[i] = g.cells()[i] == OccupancyGrid::kOccupied ? -1.0f : (clearance ? clearance->data()[i] : 0.0f);
}

std::optional<double> RayCaster::cast(const Origin& o, const Direction& d, double max_range) const {
  const float* v = cells_.data();
  return traverse(width_, height_, resolution_, inverse_resolution_, o, d, max_range / resolution_,
                          [v](std::size_t i) { return v[i]; });
}

bool RayCaster::has(Instructions instructions) {
#ifdef DSMCL_RAY_CAST_SIMD
  const bool avx512 = cpu_has_avx512(), avx2 = cpu_has_avx2();
  if (instructions == Instructions::kAvx512) return avx512;
  if (instructions == Instructions::kAvx2) return avx2;
  return true;
#else
  return instructions == Instructions::kBest || instructions == Instructions::kBaseline;
#endif
}

RayCaster::Instructions RayCaster::best() {
  if (has(Instructions::kAvx512)) return Instructions::kAvx512;
  if (has(Instructions::kAvx2)) return Instructions::kAvx2;
  return Instructions::kBaseline;
}

void RayCaster::cast_block(const Origin* origins, std::size_t n, const Direction& d, double max_range,
                           std::optional<double>* out, Instructions instructions) const {
  if (instructions == Instructions::kBest) instructions = best();
  if (!has(instructions)) instructions = Instructions::kBaseline;
#ifdef DSMCL_RAY_CAST_SIMD
  // Their ray and cell indices are 32-bit lanes; the AVX2 kernel reads cell 0
  // in lanes outside the grid.
  constexpr std::size_t kChunk = std::size_t{1} << 24;
  if (instructions != Instructions::kBaseline && !cells_.empty() && cells_.size() <= static_cast<std::size_t>(INT32_MAX)) {
    auto* kernel =
        instructions == Instructions::kAvx512 ? ray_cast_simd::cast_block_avx512 : ray_cast_simd::cast_block_avx2;
    for (std::size_t begin = 0; begin < n; begin += kChunk)
      kernel(cells_.data(), width_, height_, resolution_, inverse_resolution_, origins + begin,
             std::min(kChunk, n - begin), d, max_range / resolution_, out + begin);
    return;
  }
#endif
  // kLanes rays in turn, one step each: their dependency chains (each step
  // waits for the last) overlap; a lane whose ray ends takes the next.
  constexpr int kLanes = 4;
  const float* v = cells_.data();
  auto cell = [v](std::size_t i) { return v[i]; };
  const double t_limit = max_range / resolution_;
  Ray lanes[kLanes];
  std::size_t index[kLanes];
  bool live[kLanes];
  std::size_t next = 0;
  int active = 0;
  for (int k = 0; k < kLanes; ++k) {
    live[k] = next < n;
    if (live[k]) {
      lanes[k].start(origins[next], d, t_limit);
      index[k] = next++;
      ++active;
    }
  }
  while (active > 0)
    for (int k = 0; k < kLanes; ++k) {
      if (!live[k] || !lanes[k].step(width_, height_, resolution_, inverse_resolution_, cell, out[index[k]])) continue;
      if (next < n) {
        lanes[k].start(origins[next], d, t_limit);
        index[k] = next++;
      } else {
        live[k] = false;
        --active;
      }
    }
}

std::optional<double> cast_ray(const OccupancyGrid& g, const Eigen::Vector2d& origin, double angle, double max_range,
                               const DistanceField* clearance) {
  return cast_ray_along(g, origin, std::cos(angle), std::sin(angle), max_range, clearance);
}

std::optional<double> cast_ray_along(const OccupancyGrid& g, const Eigen::Vector2d& origin, double dx, double dy,
                                     double max_range, const DistanceField* clearance) {
  check_field(g, clearance);
  const std::int8_t* cells = g.cells().data();
  const RayCaster::Direction d(dx, dy);
  const double res = g.resolution(), inverse_res = 1.0 / res;
  // Position in cell units.
  const double px = (origin.x() - g.origin().x()) / res, py = (origin.y() - g.origin().y()) / res;
  const RayCaster::Origin o{px, py, static_cast<int>(std::floor(px)), static_cast<int>(std::floor(py))};
  const double t_limit = max_range / res;
  if (!clearance)
    return traverse(g.width(), g.height(), res, inverse_res, o, d, t_limit,
                    [cells](std::size_t i) { return cells[i] == OccupancyGrid::kOccupied ? -1.0f : 0.0f; });
  const float* field = clearance->data().data();
  return traverse(g.width(), g.height(), res, inverse_res, o, d, t_limit, [cells, field](std::size_t i) {
    return cells[i] == OccupancyGrid::kOccupied ? -1.0f : field[i];
  });
}

}  // namespace world
