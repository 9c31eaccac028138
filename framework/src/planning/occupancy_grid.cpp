#include <demir/core/error.hpp>
#include <demir/planning/occupancy_grid.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace demir::planning {

namespace {

constexpr double kMaxCells = 4.0e6;  // 100 m × 100 m at 5 cm: far beyond any arena we simulate

// Whether p lies within `grow` of the rotated box `o`.
bool near_obstacle(const Obstacle& o, const Vec2& p, double grow) {
  const Vec2 d = p - o.center;
  const double c = std::cos(o.heading), s = std::sin(o.heading);
  const Vec2 local{c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
  const Vec2 half = o.size / 2;
  const Vec2 out{std::max(0.0, std::abs(local.x()) - half.x()), std::max(0.0, std::abs(local.y()) - half.y())};
  return out.norm() <= grow;
}

}  // namespace

OccupancyGrid::OccupancyGrid(const Scenario& scenario, double resolution, double inflation) : res_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) throw InputError("planner: grid resolution must be > 0 m");
  if (!(inflation >= 0.0) || !std::isfinite(inflation)) throw InputError("planner: inflation must be >= 0 m");
  const Vec2 a = scenario.arena;
  if (!(a.x() > 0.0 && a.y() > 0.0 && std::isfinite(a.x()) && std::isfinite(a.y())))
    throw InputError("planner: the arena must have a positive, finite size");
  const double wx = std::ceil(a.x() / resolution - 1e-9), hy = std::ceil(a.y() / resolution - 1e-9);
  if (wx * hy > kMaxCells) {
    std::ostringstream msg;
    msg << "planner: a " << resolution << " m grid over a " << a.x() << " m x " << a.y() << " m arena has "
        << wx * hy << " cells, more than " << kMaxCells << "; use a coarser grid";
    throw InputError(msg.str());
  }
  w_ = std::max(1, static_cast<int>(wx));
  h_ = std::max(1, static_cast<int>(hy));
  occ_.assign(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), 0);
  for (int y = 0; y < h_; ++y) {
    for (int x = 0; x < w_; ++x) {
      const Vec2 p = center({x, y});
      bool b = false;
      if (scenario.walls)
        b = p.x() < inflation || p.y() < inflation || p.x() > a.x() - inflation || p.y() > a.y() - inflation;
      for (std::size_t k = 0; !b && k < scenario.obstacles.size(); ++k) b = near_obstacle(scenario.obstacles[k], p, inflation);
      occ_[index({x, y})] = b ? 1 : 0;
    }
  }
}

Cell OccupancyGrid::cell(const Vec2& p) const {
  return {static_cast<int>(std::floor(p.x() / res_)), static_cast<int>(std::floor(p.y() / res_))};
}

Vec2 OccupancyGrid::center(const Cell& c) const { return {(c.x + 0.5) * res_, (c.y + 0.5) * res_}; }

std::optional<Cell> OccupancyGrid::nearest_free(const Vec2& p, double radius) const {
  const Cell c0 = cell(p);
  if (!blocked(c0)) return c0;
  const int r = static_cast<int>(std::ceil(radius / res_));
  std::optional<Cell> best;
  double best_d = radius;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx) {
      const Cell c{c0.x + dx, c0.y + dy};
      if (blocked(c)) continue;
      const double d = distance(center(c), p);
      if (d <= best_d) {  // scan order breaks ties, so the answer is deterministic
        if (!best || d < best_d) best = c;
        best_d = std::min(best_d, d);
      }
    }
  return best;
}

std::size_t OccupancyGrid::free_cells() const {
  return static_cast<std::size_t>(std::count(occ_.begin(), occ_.end(), std::uint8_t{0}));
}

}  // namespace demir::planning
