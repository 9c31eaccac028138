// Table I cost functions: monotone in distance, +infinity for a robot that cannot do the task
// or cannot reach it, A* around an obstacle longer than the straight line yet finite.
#include "harness.hpp"

#include <demir/interfaces/cost_function.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using demir::test::task;
using demir::test::yaml;

demir::Scenario scenario() {
  demir::Scenario s;
  demir::WorldObject item;
  item.id = "item_a";
  item.kind = "item";
  item.pose = demir::Pose2{{1.0, 2.5}, 0.0};
  s.objects = {item};
  demir::Zone dock;
  dock.id = "dock";
  dock.center = {4.0, 2.5};
  dock.size = {0.4, 0.4};
  s.zones = {dock};
  return s;
}

class Costs : public ::testing::Test {
 protected:
  double cost(const std::string& cost_id, const std::string& params, const std::string& type_id, const demir::Task& t,
              demir::Vec2 from, const demir::RobotSpec& r) {
    const auto cf = loader_.create<demir::CostFunction>(cost_id, yaml(params, "run.yaml"));
    const auto type = loader_.create<demir::TaskType>(type_id, yaml("{}"));
    const demir::ScenarioView view(sc_);
    return cf->cost({t, r, demir::Pose2{from, 0.0}, view, type.get()});
  }
  demir::PluginLoader loader_;
  demir::Scenario sc_ = scenario();
  demir::RobotSpec gripper_ = demir::test::unplaced("g", {"gripper"});
  demir::RobotSpec plain_ = demir::test::unplaced("p");
};

TEST_F(Costs, TimeToReachGrowsWithDistanceAndIsDistanceOverSpeed) {
  const auto t = task("t", "pickup", "object: item_a");
  double prev = -1.0;
  for (double x : {1.0, 1.5, 2.0, 3.0, 4.5}) {
    const double c = cost("time-to-reach", "{}", "pickup", t, {x, 2.5}, gripper_);
    EXPECT_GT(c, prev) << x;
    EXPECT_NEAR(c, (x - 1.0) / gripper_.max_speed, 1e-9) << x;
    prev = c;
  }
}

TEST_F(Costs, ARobotWithoutTheTypesCapabilityCannotDoIt) {
  const auto t = task("t", "pickup", "object: item_a");
  EXPECT_TRUE(std::isinf(cost("time-to-reach", "{}", "pickup", t, {2.0, 2.0}, plain_)));
  // locate needs nothing: the same robot may do it.
  EXPECT_TRUE(std::isfinite(cost("time-to-reach", "{}", "locate", task("l", "locate", "object: item_a"), {2.0, 2.0}, plain_)));
}

TEST_F(Costs, ARemovedObjectCannotBeReached) {
  const auto t = task("t", "pickup", "object: item_a");
  sc_.objects.clear();  // the view now knows no pose for it
  EXPECT_TRUE(std::isinf(cost("time-to-reach", "{}", "pickup", t, {2.0, 2.0}, gripper_)));
  EXPECT_TRUE(std::isinf(cost("time-to-transport", "{}", "deliver", task("d", "deliver", "object: item_a\ntarget: dock"),
                              {2.0, 2.0}, gripper_)));
}

TEST_F(Costs, TimeToTransportIsReachPlusCarry) {
  const auto t = task("t", "deliver", "object: item_a\ntarget: dock");
  const double reach = 0.5, carry = 3.0;  // from (0.5, 2.5) to the item, then to the dock
  EXPECT_NEAR(cost("time-to-transport", "{}", "deliver", t, {0.5, 2.5}, gripper_), (reach + carry) / 0.075, 1e-9);
  EXPECT_NEAR(cost("time-to-transport", "transport_speed: 0.5", "deliver", t, {0.5, 2.5}, gripper_),
              reach / 0.075 + carry / (0.5 * 0.075), 1e-9);
  // Monotone in the robot's distance to the object.
  EXPECT_LT(cost("time-to-transport", "{}", "deliver", t, {1.2, 2.5}, gripper_),
            cost("time-to-transport", "{}", "deliver", t, {0.2, 2.5}, gripper_));
}

TEST_F(Costs, TimeToCoverGrowsWithTheRegionAndShrinksWithTheLaneWidth) {
  const demir::Vec2 from{0.5, 0.5};
  const double small = cost("time-to-cover", "{}", "clean", task("c", "clean", "region: {center: [2, 2], size: [0.5, 0.5]}"), from, plain_);
  const double big = cost("time-to-cover", "{}", "clean", task("c", "clean", "region: {center: [2, 2], size: [1.0, 1.0]}"), from, plain_);
  const double wide = cost("time-to-cover", "{}", "clean",
                           task("c", "clean", "region: {center: [2, 2], size: [1.0, 1.0]}\nlane_width: 0.2"), from, plain_);
  EXPECT_LT(small, big);
  EXPECT_LT(wide, big);
  // Reaching it counts: farther away costs more.
  const double far = cost("time-to-cover", "{}", "clean", task("c", "clean", "region: {center: [2, 2], size: [0.5, 0.5]}"),
                          {4.5, 4.5}, plain_);
  EXPECT_GT(far, small);
  // Two robots each sweep half: the share costs less.
  const double shared = cost("time-to-cover", "{}", "clean",
                             task("c", "clean", "region: {center: [2, 2], size: [1.0, 1.0]}", 2), from, plain_);
  EXPECT_LT(shared, big);
}

TEST_F(Costs, AStarGoesAroundAWallAndCostsMoreThanTheStraightLine) {
  // A wall between the robot and the item, with a gap at the top.
  sc_.obstacles.push_back({{2.0, 2.0}, {0.1, 4.0}, 0.0});
  sc_.objects[0].pose = demir::Pose2{{3.0, 1.0}, 0.0};
  const auto t = task("t", "pickup", "object: item_a");
  const double straight = cost("time-to-reach", "{}", "pickup", t, {1.0, 1.0}, gripper_);
  const double astar = cost("time-to-reach", "planner: astar\ngrid: 0.05", "pickup", t, {1.0, 1.0}, gripper_);
  EXPECT_NEAR(straight, 2.0 / 0.075, 1e-9);
  ASSERT_TRUE(std::isfinite(astar));
  // Up to the gap above y = 4 and down again: at least 2 × sqrt(1² + 3²) m.
  EXPECT_GT(astar * 0.075, 2.0 * std::sqrt(10.0) - 0.05);
  EXPECT_LT(astar * 0.075, 2.0 * std::sqrt(10.0) + 0.4);
  // Without an obstacle in the way A* equals the straight line.
  const double clear = cost("time-to-reach", "planner: astar", "pickup", t, {3.0, 3.0}, gripper_);
  EXPECT_NEAR(clear, 2.0 / 0.075, 1e-9);
}

TEST_F(Costs, AStarSaysInfinityWhenTheObjectIsWalledIn) {
  // Four walls around the item.
  sc_.obstacles = {{{3.0, 0.7}, {1.0, 0.1}, 0.0}, {{3.0, 1.3}, {1.0, 0.1}, 0.0}, {{2.5, 1.0}, {0.1, 0.7}, 0.0}, {{3.5, 1.0}, {0.1, 0.7}, 0.0}};
  sc_.objects[0].pose = demir::Pose2{{3.0, 1.0}, 0.0};
  const auto t = task("t", "pickup", "object: item_a");
  EXPECT_TRUE(std::isinf(cost("time-to-reach", "planner: astar", "pickup", t, {1.0, 1.0}, gripper_)));
  EXPECT_TRUE(std::isfinite(cost("time-to-reach", "{}", "pickup", t, {1.0, 1.0}, gripper_)));
}

TEST_F(Costs, AWorldWithoutSpaceCostsNothingToReach) {
  const auto cf = loader_.create<demir::CostFunction>("time-to-reach", yaml("{}"));
  const auto type = loader_.create<demir::TaskType>("pickup", yaml("{}"));
  const demir::ScenarioView flat(sc_, 0.0, false);
  const auto t = task("t", "pickup", "object: item_a");
  EXPECT_DOUBLE_EQ(cf->cost({t, gripper_, demir::Pose2{{4.0, 4.0}, 0.0}, flat, type.get()}), 0.0);
}

}  // namespace
