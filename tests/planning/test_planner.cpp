// Grid A* around known obstacles: the grid marks inflated obstacles and walls, paths avoid
// them, are no shorter than the straight line, are finite when a way exists and absent when not.
#include <demir/planning/grid_planner.hpp>
#include <demir/planning/region.hpp>
#include <demir/planning/travel_estimator.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using demir::Vec2;
using demir::planning::GridPlanner;
using demir::planning::OccupancyGrid;

demir::Scenario arena_with(std::vector<demir::Obstacle> obstacles) {
  demir::Scenario s;
  s.obstacles = std::move(obstacles);
  return s;
}

TEST(OccupancyGrid, MarksInflatedObstaclesAndWalls) {
  const auto s = arena_with({{{2.5, 2.5}, {0.2, 0.2}, 0.0}});
  const OccupancyGrid g(s, 0.05, 0.05);
  EXPECT_EQ(g.width(), 100);
  EXPECT_EQ(g.height(), 100);
  EXPECT_TRUE(g.blocked(g.cell({2.5, 2.5})));
  EXPECT_TRUE(g.blocked(g.cell({2.64, 2.5})));   // within the 5 cm inflation
  EXPECT_FALSE(g.blocked(g.cell({2.72, 2.5})));  // beyond it
  EXPECT_TRUE(g.blocked(g.cell({0.02, 1.0})));   // the wall, inflated
  EXPECT_TRUE(g.blocked({-1, 3}));               // outside the grid
  EXPECT_LT(g.free_cells(), 100u * 100u);
}

TEST(OccupancyGrid, RotatedObstaclesAreRotated) {
  // A long thin bar turned 90°: it now spans y, not x.
  const auto s = arena_with({{{2.5, 2.5}, {2.0, 0.1}, M_PI / 2}});
  const OccupancyGrid g(s, 0.05, 0.0);
  EXPECT_TRUE(g.blocked(g.cell({2.5, 3.3})));
  EXPECT_FALSE(g.blocked(g.cell({3.3, 2.5})));
}

TEST(OccupancyGrid, RefusesBadResolutionsWithAClearError) {
  const auto s = arena_with({});
  EXPECT_THROW(OccupancyGrid(s, 0.0, 0.0), demir::InputError);
  EXPECT_THROW(OccupancyGrid(s, -1.0, 0.0), demir::InputError);
  EXPECT_THROW(OccupancyGrid(s, 0.05, -0.1), demir::InputError);
  demir::Scenario huge;
  huge.arena = {1000.0, 1000.0};
  try {
    OccupancyGrid g(huge, 0.01, 0.0);
    ADD_FAILURE() << "a 10^10-cell grid was built";
  } catch (const demir::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coarser"), std::string::npos) << e.what();
  }
}

TEST(GridPlanner, OpenArenaPathIsTheStraightLine) {
  const auto s = arena_with({});
  const OccupancyGrid g(s, 0.05, 0.035);
  const auto p = GridPlanner(g).plan({1.0, 1.0}, {4.0, 3.0});
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->length, std::sqrt(9.0 + 4.0), 1e-9);
  EXPECT_EQ(p->waypoints.size(), 2u);
  EXPECT_EQ(p->waypoints.front(), Vec2(1.0, 1.0));
  EXPECT_EQ(p->waypoints.back(), Vec2(4.0, 3.0));
}

TEST(GridPlanner, GoesAroundAnObstacleLongerThanStraightButFinite) {
  const auto s = arena_with({{{2.5, 2.5}, {0.2, 2.0}, 0.0}});
  const OccupancyGrid g(s, 0.05, 0.035);
  const GridPlanner planner(g);
  const Vec2 a{1.5, 2.5}, b{3.5, 2.5};
  EXPECT_FALSE(planner.line_of_sight(a, b));
  const auto p = planner.plan(a, b);
  ASSERT_TRUE(p);
  EXPECT_GT(p->length, 2.0 + 0.1);
  // Round the end of the bar (y = 3.5 + inflation): at most a little over the taut string.
  const double taut = 2.0 * std::hypot(1.0 - 0.1, 1.0 + 0.035);
  EXPECT_LT(p->length, taut + 0.3);
  // Every segment of the path is collision-free.
  for (std::size_t k = 1; k < p->waypoints.size(); ++k) EXPECT_TRUE(planner.line_of_sight(p->waypoints[k - 1], p->waypoints[k]));
}

TEST(GridPlanner, NoPathIntoAnEnclosure) {
  const auto s = arena_with({{{3.0, 0.7}, {1.0, 0.1}, 0.0}, {{3.0, 1.3}, {1.0, 0.1}, 0.0}, {{2.5, 1.0}, {0.1, 0.7}, 0.0}, {{3.5, 1.0}, {0.1, 0.7}, 0.0}});
  const OccupancyGrid g(s, 0.05, 0.035);
  EXPECT_FALSE(GridPlanner(g).plan({1.0, 1.0}, {3.0, 1.0}));
  EXPECT_FALSE(GridPlanner(g).plan({1.0, 1.0}, {std::nan(""), 1.0}));
}

TEST(GridPlanner, SamePlanEveryTime) {
  const auto s = arena_with({{{2.5, 2.5}, {0.5, 0.5}, 0.3}, {{1.5, 3.5}, {1.0, 0.2}, 0.0}});
  const OccupancyGrid g(s, 0.05, 0.035);
  const auto a = GridPlanner(g).plan({0.5, 4.5}, {4.0, 1.0});
  const auto b = GridPlanner(g).plan({0.5, 4.5}, {4.0, 1.0});
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->waypoints, b->waypoints);
}

TEST(TravelEstimator, StraightByDefaultAStarOnRequest) {
  const auto s = arena_with({{{2.5, 2.5}, {0.2, 2.0}, 0.0}});
  const demir::planning::TravelEstimator straight(demir::Params{});
  EXPECT_DOUBLE_EQ(straight.distance(s, 0.035, {1.5, 2.5}, {3.5, 2.5}), 2.0);
  const demir::planning::TravelEstimator astar(demir::planning::TravelEstimator::Planner::astar, 0.05);
  const double d = astar.distance(s, 0.035, {1.5, 2.5}, {3.5, 2.5});
  EXPECT_GT(d, 2.1);
  EXPECT_TRUE(std::isfinite(d));
  // Cached grid, same answer.
  EXPECT_DOUBLE_EQ(astar.distance(s, 0.035, {1.5, 2.5}, {3.5, 2.5}), d);
  EXPECT_THROW(demir::planning::TravelEstimator(demir::planning::TravelEstimator::Planner::astar, 0.0), demir::InputError);
}

TEST(Region, StripsTileTheRegion) {
  const demir::planning::Region r{{2.0, 2.0}, {1.0, 0.6}};
  double area = 0.0;
  for (int k = 0; k < 3; ++k) {
    const auto s = demir::planning::strip(r, k, 3);
    EXPECT_NEAR(s.size.y(), 0.2, 1e-12);
    EXPECT_NEAR(s.center.y(), 1.7 + 0.2 * (k + 0.5), 1e-12);
    area += s.size.x() * s.size.y();
  }
  EXPECT_NEAR(area, 0.6, 1e-12);
  // Narrower lanes, longer sweep.
  EXPECT_GT(demir::planning::coverage_length(r, 0.05, 0.035), demir::planning::coverage_length(r, 0.1, 0.035));
}

}  // namespace
