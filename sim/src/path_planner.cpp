#include "sim/path_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace sim {
namespace {

bool cell_passable(const world::OccupancyGrid& map, const world::DistanceField& field, int col, int row,
                   double clearance) {
  return map.in_bounds(col, row) && map.at(col, row) == world::OccupancyGrid::kFree && field.at(col, row) >= clearance;
}

// Points every quarter cell from a to b, both ends included.
template <typename Visit>
bool all_along(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double resolution, Visit&& ok) {
  const int steps = 1 + static_cast<int>(std::ceil((b - a).norm() / (0.25 * resolution)));
  for (int k = 0; k <= steps; ++k)
    if (!ok(a + (b - a) * (static_cast<double>(k) / steps))) return false;
  return true;
}

// The nearest passable cell (by distance, then index) within `radius` of
// `from` that `from` reaches in a straight line over free cells.
std::optional<int> escape_cell(const world::OccupancyGrid& map, const world::DistanceField& field,
                               const Eigen::Vector2d& from, double clearance, double radius) {
  const world::CellIndex c = map.cell_of(from);
  const int reach = static_cast<int>(std::ceil(radius / map.resolution()));
  std::vector<std::pair<double, int>> candidates;
  for (int row = c.row - reach; row <= c.row + reach; ++row)
    for (int col = c.col - reach; col <= c.col + reach; ++col) {
      if (!cell_passable(map, field, col, row, clearance)) continue;
      const double d = (map.cell_center(col, row) - from).norm();
      if (d <= radius) candidates.emplace_back(d, row * map.width() + col);
    }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [d, index] : candidates) {
    const Eigen::Vector2d target = map.cell_center(index % map.width(), index / map.width());
    if (all_along(from, target, map.resolution(), [&](const Eigen::Vector2d& p) { return map.is_free(p); }))
      return index;
  }
  return std::nullopt;
}

// A* from cell `start` to cell `goal`; the cells of the path, start first.
std::optional<std::vector<int>> astar(const world::OccupancyGrid& map, const world::DistanceField& field, int start,
                                      int goal, double clearance) {
  const int w = map.width();
  const std::size_t n = static_cast<std::size_t>(w) * map.height();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<bool> closed(n, false);
  const int goal_col = goal % w, goal_row = goal / w;
  auto heuristic = [&](int index) {  // octile distance, in cells
    const int dx = std::abs(index % w - goal_col), dy = std::abs(index / w - goal_row);
    return std::max(dx, dy) + (M_SQRT2 - 1.0) * std::min(dx, dy);
  };
  // (estimated total, cell): equal estimates pop the lower cell index first.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  cost[start] = 0.0;
  open.emplace(heuristic(start), start);
  while (!open.empty()) {
    const int current = open.top().second;
    open.pop();
    if (closed[current]) continue;
    closed[current] = true;
    if (current == goal) break;
    const int col = current % w, row = current / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !cell_passable(map, field, col + dx, row + dy, clearance)) continue;
        // A diagonal step needs both side cells, or the disc would clip the corner.
        if (dx != 0 && dy != 0 &&
            !(cell_passable(map, field, col + dx, row, clearance) &&
              cell_passable(map, field, col, row + dy, clearance)))
          continue;
        const int next = (row + dy) * w + col + dx;
        const double g = cost[current] + ((dx != 0 && dy != 0) ? M_SQRT2 : 1.0);
        if (closed[next] || g >= cost[next]) continue;
        cost[next] = g;
        parent[next] = current;
        open.emplace(g + heuristic(next), next);
      }
  }
  if (!closed[goal]) return std::nullopt;
  std::vector<int> cells;
  for (int c = goal; c != -1; c = parent[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

}  // namespace

bool passable(const world::OccupancyGrid& map, const world::DistanceField& field, const Eigen::Vector2d& point,
              double clearance) {
  const world::CellIndex c = map.cell_of(point);
  return cell_passable(map, field, c.col, c.row, clearance);
}

bool segment_clear(const world::OccupancyGrid& map, const world::DistanceField& field, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b, double clearance) {
  return all_along(a, b, map.resolution(),
                   [&](const Eigen::Vector2d& p) { return passable(map, field, p, clearance); });
}

std::optional<std::vector<Eigen::Vector2d>> plan_path(const world::OccupancyGrid& map,
                                                      const world::DistanceField& field, const Eigen::Vector2d& from,
                                                      const Eigen::Vector2d& to, double clearance,
                                                      double start_escape) {
  assert(field.width() == map.width() && field.height() == map.height() && field.max_distance() >= clearance);
  if (!passable(map, field, to, clearance)) return std::nullopt;
  std::vector<Eigen::Vector2d> route{from};
  const world::CellIndex from_cell = map.cell_of(from);
  int start = from_cell.row * map.width() + from_cell.col;
  if (!passable(map, field, from, clearance)) {
    const std::optional<int> escape = escape_cell(map, field, from, clearance, start_escape);
    if (!escape) return std::nullopt;
    start = *escape;
    route.push_back(map.cell_center(start % map.width(), start / map.width()));
  }
  const world::CellIndex to_cell = map.cell_of(to);
  const auto cells = astar(map, field, start, to_cell.row * map.width() + to_cell.col, clearance);
  if (!cells) return std::nullopt;

  // The cell centres between the ends, then the exact ends.
  std::vector<Eigen::Vector2d> points{route.back()};
  for (std::size_t i = 1; i + 1 < cells->size(); ++i)
    points.push_back(map.cell_center((*cells)[i] % map.width(), (*cells)[i] / map.width()));
  points.push_back(to);
  // Line of sight: from each kept point, jump to the furthest point in a row
  // still in sight (at least the next one: every A* step is passable).
  std::size_t anchor = 0;
  while (anchor + 1 < points.size()) {
    std::size_t reach = anchor + 1;
    while (reach + 1 < points.size() && segment_clear(map, field, points[anchor], points[reach + 1], clearance))
      ++reach;
    route.push_back(points[reach]);
    anchor = reach;
  }
  if (route.size() >= 2 && (route[route.size() - 2] - route.back()).norm() < 1e-12) route.pop_back();
  return route;
}

double polyline_length(const std::vector<Eigen::Vector2d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace sim
