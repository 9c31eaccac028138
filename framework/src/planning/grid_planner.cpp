#include <demir/planning/grid_planner.hpp>

#include <cmath>
#include <limits>
#include <queue>

namespace demir::planning {

namespace {

struct Open {
  double f;
  std::uint64_t order;  // insertion order: equal f pops first-in first, deterministically
  std::size_t cell;
  bool operator>(const Open& o) const { return f != o.f ? f > o.f : order > o.order; }
};

double octile(const Cell& a, const Cell& b, double res) {
  const double dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
}

}  // namespace

double polyline_length(const std::vector<Vec2>& points) {
  double l = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) l += distance(points[k - 1], points[k]);
  return l;
}

bool GridPlanner::line_of_sight(const Vec2& a, const Vec2& b) const {
  // Sample at a quarter cell: conservative enough for inflated obstacles, and cheap.
  const double d = distance(a, b);
  const int n = std::max(1, static_cast<int>(std::ceil(d / (grid_.resolution() * 0.25))));
  for (int k = 0; k <= n; ++k) {
    const Vec2 p = a + (b - a) * (static_cast<double>(k) / n);
    if (grid_.blocked(grid_.cell(p))) return false;
  }
  return true;
}

std::optional<Path> GridPlanner::plan(const Vec2& from, const Vec2& to) const {
  if (!from.allFinite() || !to.allFinite()) return std::nullopt;
  const double snap = 2.0 * grid_.resolution();
  const auto s = grid_.nearest_free(from, snap), g = grid_.nearest_free(to, snap);
  if (!s || !g) return std::nullopt;
  const double res = grid_.resolution();
  const std::size_t n = static_cast<std::size_t>(grid_.width()) * static_cast<std::size_t>(grid_.height());
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  std::vector<std::uint8_t> closed(n, 0);
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
  std::uint64_t order = 0;
  const std::size_t si = grid_.index(*s), gi = grid_.index(*g);
  cost[si] = 0.0;
  open.push({octile(*s, *g, res), order++, si});
  const auto cell_of = [&](std::size_t i) {
    return Cell{static_cast<int>(i % static_cast<std::size_t>(grid_.width())),
                static_cast<int>(i / static_cast<std::size_t>(grid_.width()))};
  };
  bool found = false;
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.cell]) continue;
    closed[top.cell] = 1;
    if (top.cell == gi) {
      found = true;
      break;
    }
    const Cell c = cell_of(top.cell);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell nb{c.x + dx, c.y + dy};
        if (grid_.blocked(nb)) continue;
        // No corner cutting: a diagonal move needs both side cells free.
        if (dx != 0 && dy != 0 && (grid_.blocked({c.x + dx, c.y}) || grid_.blocked({c.x, c.y + dy}))) continue;
        const std::size_t ni = grid_.index(nb);
        const double step = (dx != 0 && dy != 0) ? res * std::sqrt(2.0) : res;
        const double nc = cost[top.cell] + step;
        if (nc < cost[ni]) {
          cost[ni] = nc;
          parent[ni] = top.cell;
          open.push({nc + octile(nb, *g, res), order++, ni});
        }
      }
  }
  if (!found) return std::nullopt;

  std::vector<Vec2> cells;
  for (std::size_t i = gi; i != n; i = parent[i]) cells.push_back(grid_.center(cell_of(i)));
  std::reverse(cells.begin(), cells.end());
  cells.front() = grid_.blocked(grid_.cell(from)) ? cells.front() : from;
  cells.back() = grid_.blocked(grid_.cell(to)) ? cells.back() : to;
  // Any-angle shortening: from each kept point, jump to the farthest point still in sight.
  Path out;
  std::size_t k = 0;
  out.waypoints.push_back(cells.front());
  while (k + 1 < cells.size()) {
    std::size_t j = cells.size() - 1;
    while (j > k + 1 && !line_of_sight(cells[k], cells[j])) --j;
    out.waypoints.push_back(cells[j]);
    k = j;
  }
  out.length = polyline_length(out.waypoints);
  return out;
}

}  // namespace demir::planning
