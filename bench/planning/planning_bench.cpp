// What `planner: astar` costs a cost query against the straight-line default, in the same run:
// a 5 m x 5 m arena with a wall that blocks the direct line (so A* really searches) at 5 cm and
// 2.5 cm grids. Baseline: the straight distance. Grids are built once, as the estimator caches.
#include <demir/planning/grid_planner.hpp>
#include <demir/planning/travel_estimator.hpp>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using demir::Vec2;
using demir::planning::TravelEstimator;

demir::Scenario arena() {
  demir::Scenario s;
  s.obstacles = {{{2.5, 2.0}, {0.1, 4.0}, 0.0}, {{1.2, 3.8}, {1.0, 0.1}, 0.0}, {{3.8, 1.2}, {0.8, 0.8}, 0.4}};
  return s;
}

void run(benchmark::State& state, const TravelEstimator& est) {
  const auto s = arena();
  const Vec2 a{1.0, 1.0}, b{4.5, 3.0};  // around the wall, through the gap above y = 4
  // Builds and caches the grid, and checks the query really plans (an unreachable goal is fast).
  if (!std::isfinite(est.distance(s, 0.035, a, b))) {
    state.SkipWithError("no path: the benchmark would measure a refusal");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(est.distance(s, 0.035, a, b));
}

void BM_Straight(benchmark::State& state) { run(state, TravelEstimator(TravelEstimator::Planner::straight, 0.05)); }
void BM_AStar5cm(benchmark::State& state) { run(state, TravelEstimator(TravelEstimator::Planner::astar, 0.05)); }
void BM_AStar2_5cm(benchmark::State& state) { run(state, TravelEstimator(TravelEstimator::Planner::astar, 0.025)); }

// Building the 5 cm grid (once per scenario and robot radius).
void BM_GridBuild5cm(benchmark::State& state) {
  const auto s = arena();
  for (auto _ : state) benchmark::DoNotOptimize(demir::planning::OccupancyGrid(s, 0.05, 0.035).free_cells());
}

BENCHMARK(BM_Straight);
BENCHMARK(BM_AStar5cm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AStar2_5cm)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GridBuild5cm)->Unit(benchmark::kMicrosecond);

}  // namespace
