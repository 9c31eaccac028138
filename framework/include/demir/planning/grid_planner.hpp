#pragma once
// Shortest paths on an OccupancyGrid: A* over 8-connected cells (no corner cutting) with the
// octile heuristic, then shortened by line-of-sight (any-angle) smoothing, so the length is close
// to the true shortest collision-free path rather than a staircase. Deterministic: ties are
// broken by insertion order.
#include <demir/planning/occupancy_grid.hpp>

#include <optional>
#include <vector>

namespace demir::planning {

struct Path {
  std::vector<Vec2> waypoints;  // from the start to the goal, both included
  double length{0.0};           // m
};

class DEMIR_API GridPlanner {
 public:
  explicit GridPlanner(const OccupancyGrid& grid) : grid_(grid) {}
  // nullopt when the goal cannot be reached (enclosed, or start/goal deep inside an obstacle:
  // they are snapped to the nearest free cell within two cells first).
  [[nodiscard]] std::optional<Path> plan(const Vec2& from, const Vec2& to) const;
  // Whether the straight segment a-b crosses only free cells.
  [[nodiscard]] bool line_of_sight(const Vec2& a, const Vec2& b) const;

 private:
  const OccupancyGrid& grid_;
};

// Sum of the segment lengths of a polyline.
DEMIR_API double polyline_length(const std::vector<Vec2>& points);

}  // namespace demir::planning
