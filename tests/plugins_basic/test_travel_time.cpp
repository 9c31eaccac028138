// travel-time through the loader: distance over speed plus duration, monotone, 0 travel
// without space, infinite for robots that cannot do the task.
#include "params.hpp"

#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using demir::test::yaml;

struct Rig {
  demir::PluginLoader loader;
  std::shared_ptr<demir::TaskType> work = loader.create<demir::TaskType>("work", yaml("{}"));
  std::shared_ptr<demir::CostFunction> cost = loader.create<demir::CostFunction>("travel-time", yaml("{}"));
  demir::Scenario scenario;
  demir::Task task;
  demir::RobotSpec robot;
  Rig() {
    task.id = "t";
    task.type = "work";
    task.slots = {demir::Slot{.capabilities = {"R1"}, .count = 1, .where = {}}};
    task.relinfo = yaml("{duration: 4, location: [3, 1]}");
    robot.id = "r";
    robot.capabilities = {"R1"};
    robot.max_speed = 0.1;
  }
  double at(double x, const demir::WorldView& view) const {
    return cost->cost({task, robot, demir::Pose2{{x, 1.0}, 0.0}, view, work.get()});
  }
};

TEST(TravelTime, DistanceOverSpeedPlusDuration) {
  Rig rig;
  const demir::ScenarioView view(rig.scenario);
  EXPECT_NEAR(rig.at(1.0, view), 2.0 / 0.1 + 4.0, 1e-12);
  EXPECT_NEAR(rig.at(3.0, view), 4.0, 1e-12);
}

TEST(TravelTime, MonotoneInDistance) {
  Rig rig;
  const demir::ScenarioView view(rig.scenario);
  double previous = rig.at(3.0, view);
  for (double x = 3.0; x >= -20.0; x -= 0.37) {
    const double c = rig.at(x, view);
    EXPECT_TRUE(std::isfinite(c));
    EXPECT_GE(c, previous);
    previous = c;
  }
}

TEST(TravelTime, NoTravelWithoutSpaceOrLocation) {
  Rig rig;
  const demir::ScenarioView flat(rig.scenario, 0.0, false);
  EXPECT_DOUBLE_EQ(rig.at(-100.0, flat), 4.0);
  rig.task.relinfo = yaml("duration: 4");
  const demir::ScenarioView view(rig.scenario);
  EXPECT_DOUBLE_EQ(rig.at(-100.0, view), 4.0);
}

TEST(TravelTime, InfiniteWhenTheRobotCannot) {
  Rig rig;
  const demir::ScenarioView view(rig.scenario);
  rig.robot.capabilities = {"R2"};
  EXPECT_TRUE(std::isinf(rig.at(1.0, view)));
  rig.robot.capabilities = {"R1"};
  rig.robot.max_speed = 0.0;
  EXPECT_TRUE(std::isinf(rig.at(1.0, view)));
  EXPECT_DOUBLE_EQ(rig.at(3.0, view), 4.0);  // already there
}

TEST(TravelTime, DurationWeightParam) {
  Rig rig;
  auto c = rig.loader.create<demir::CostFunction>("travel-time", yaml("duration_weight: 0"));
  const demir::ScenarioView view(rig.scenario);
  EXPECT_NEAR(c->cost({rig.task, rig.robot, demir::Pose2{{1.0, 1.0}, 0.0}, view, rig.work.get()}), 20.0, 1e-12);
  EXPECT_THROW(rig.loader.create<demir::CostFunction>("travel-time", yaml("duration_weight: -1")), demir::InputError);
}

}  // namespace
