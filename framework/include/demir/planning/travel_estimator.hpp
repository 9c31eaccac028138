#pragma once
// How far a robot must drive between two points, for the cost functions of Table I: straight
// line by default, or (planner: astar) the A* path on a grid around the scenario's known
// obstacles. Grids are built once per (scenario, robot radius) and kept: the selector asks for
// costs many times per decision.
#include <demir/config/params.hpp>
#include <demir/mission/scenario.hpp>
#include <demir/planning/occupancy_grid.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

namespace demir::planning {

class DEMIR_API TravelEstimator {
 public:
  enum class Planner { straight, astar };
  // Reads `planner` (straight | astar, default straight) and `grid` (m, default 0.05).
  explicit TravelEstimator(const Params& params);
  TravelEstimator(Planner planner, double grid);
  // The keys the constructor reads, for Params::allow().
  static std::vector<std::string> keys();

  // Metres from a to b for a robot of `radius`; +infinity when no path exists.
  [[nodiscard]] double distance(const Scenario& scenario, double radius, const Vec2& a, const Vec2& b) const;
  [[nodiscard]] Planner planner() const { return planner_; }

 private:
  std::shared_ptr<const OccupancyGrid> grid_for(const Scenario& scenario, double radius) const;
  Planner planner_{Planner::straight};
  double grid_{0.05};
  // Keyed by the scenario's address and what the grid depends on, so a scenario rebuilt at the
  // same address with other obstacles gets a new grid.
  using Key = std::tuple<const Scenario*, double, double, double, std::size_t, double>;
  mutable std::mutex mutex_;
  mutable std::map<Key, std::shared_ptr<const OccupancyGrid>> grids_;
};

}  // namespace demir::planning
