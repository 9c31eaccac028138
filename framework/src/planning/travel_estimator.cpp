#include <demir/planning/grid_planner.hpp>
#include <demir/planning/travel_estimator.hpp>

#include <cmath>
#include <limits>

namespace demir::planning {

std::vector<std::string> TravelEstimator::keys() { return {"planner", "grid"}; }

TravelEstimator::TravelEstimator(const Params& params) {
  const std::string p = params.string("planner", "straight");
  if (p == "astar") planner_ = Planner::astar;
  else if (p != "straight") params.fail("planner", "'planner': expected 'straight' or 'astar', found '" + p + "'");
  grid_ = params.number("grid", 0.05, "m");
  if (!(grid_ >= 0.005)) params.fail("grid", "'grid': must be >= 0.005 m");
}

TravelEstimator::TravelEstimator(Planner planner, double grid) : planner_(planner), grid_(grid) {
  if (!(grid_ >= 0.005) || !std::isfinite(grid_)) throw InputError("planner: grid must be >= 0.005 m");
}

std::shared_ptr<const OccupancyGrid> TravelEstimator::grid_for(const Scenario& s, double radius) const {
  double sum = 0.0;  // a cheap fingerprint of the obstacles
  for (const auto& o : s.obstacles) sum += o.center.x() * 3.0 + o.center.y() * 5.0 + o.size.x() * 7.0 + o.size.y() * 11.0 + o.heading;
  const Key key{&s, s.arena.x(), s.arena.y(), radius, s.obstacles.size(), sum + (s.walls ? 0.5 : 0.0)};
  std::lock_guard lock(mutex_);
  auto it = grids_.find(key);
  if (it != grids_.end()) return it->second;
  if (grids_.size() > 16) grids_.clear();  // bounded: a long run sees few scenarios
  auto g = std::make_shared<const OccupancyGrid>(s, grid_, radius);
  grids_.emplace(key, g);
  return g;
}

double TravelEstimator::distance(const Scenario& scenario, double radius, const Vec2& a, const Vec2& b) const {
  if (!a.allFinite() || !b.allFinite()) return std::numeric_limits<double>::infinity();
  const double straight = demir::distance(a, b);
  if (planner_ == Planner::straight || straight == 0.0) return straight;
  const auto grid = grid_for(scenario, std::max(0.0, radius));
  const GridPlanner planner(*grid);
  // Nothing in the way: the straight line is the shortest path.
  if (planner.line_of_sight(a, b)) return straight;
  const auto path = planner.plan(a, b);
  return path ? std::max(straight, path->length) : std::numeric_limits<double>::infinity();
}

}  // namespace demir::planning
