// The work task type through the loader: relinfo validation, locations, and execution on the
// abstract and kinematic worlds with the gathering handshake.
#include "params.hpp"
#include "support/world_context.hpp"

#include <demir/interfaces/task_type.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

namespace {

using demir::Progress;
using demir::test::yaml;

demir::Task work_task(const std::string& relinfo) {
  demir::Task t;
  t.id = "j2";
  t.type = "work";
  t.slots = {demir::Slot{.capabilities = {"R1"}, .count = 1, .where = {}}};
  t.relinfo = yaml(relinfo);
  return t;
}

struct Rig {
  demir::PluginLoader loader;
  std::shared_ptr<demir::TaskType> type = loader.create<demir::TaskType>("work", yaml("{}"));
  demir::Scenario scenario;
};

std::string refusal(const demir::TaskType& type, const demir::Task& task, const demir::Scenario& s) {
  try {
    type.validate(task, s);
  } catch (const demir::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Work, ValidatesRelinfoWithLocations) {
  Rig rig;
  const auto& type = *rig.type;
  EXPECT_EQ(refusal(type, work_task("duration: 8"), rig.scenario), "");
  EXPECT_EQ(refusal(type, work_task("{duration: 0, location: [1, 2]}"), rig.scenario), "");
  const std::string missing = refusal(type, work_task("location: [1, 2]"), rig.scenario);
  EXPECT_NE(missing.find("duration"), std::string::npos) << missing;
  EXPECT_NE(missing.find("test.yaml"), std::string::npos) << missing;
  EXPECT_NE(refusal(type, work_task("duration: -1"), rig.scenario), "");
  EXPECT_NE(refusal(type, work_task("duration: many"), rig.scenario), "");
  const std::string typo = refusal(type, work_task("{duration: 1, locaton: [1, 1]}"), rig.scenario);
  EXPECT_NE(typo.find("location"), std::string::npos) << typo;  // the nearest key suggested
  const std::string outside = refusal(type, work_task("duration: 1\nlocation: [6, 1]"), rig.scenario);
  EXPECT_NE(outside.find("outside the arena"), std::string::npos) << outside;
  EXPECT_NE(outside.find("test.yaml:2:"), std::string::npos) << outside;  // points at the location key's line
  EXPECT_NE(refusal(type, work_task("{duration: 1, location: [1]}"), rig.scenario), "");
}

TEST(Work, LocationsDurationAndDefaultCost) {
  Rig rig;
  const auto task = work_task("{duration: 8, location: [1, 2]}");
  const demir::ScenarioView spatial(rig.scenario), flat(rig.scenario, 0.0, false);
  EXPECT_EQ(rig.type->default_cost_function(), "travel-time");
  EXPECT_DOUBLE_EQ(rig.type->estimated_duration(task, spatial), 8.0);
  ASSERT_TRUE(rig.type->start_location(task, spatial));
  EXPECT_EQ(*rig.type->start_location(task, spatial), demir::Vec2(1, 2));
  EXPECT_EQ(*rig.type->final_location(task, spatial), demir::Vec2(1, 2));
  EXPECT_FALSE(rig.type->start_location(task, flat));
  EXPECT_FALSE(rig.type->start_location(work_task("duration: 8"), spatial));
  EXPECT_THROW(rig.loader.create<demir::TaskType>("work", yaml("tolerance: 0")), demir::InputError);
  EXPECT_THROW(rig.loader.create<demir::TaskType>("work", yaml("settle_time: 0")), demir::InputError);
}

TEST(Work, AchievedAfterItsDurationOnAbstract) {
  Rig rig;
  auto world = rig.loader.create<demir::WorldModel>("abstract", yaml("{}"));
  demir::Team team;
  team.robots.resize(1);
  team.robots[0].id = "r1_1";
  team.robots[0].capabilities = {"R1"};
  world->setup(rig.scenario, team, 1);
  const auto task = work_task("duration: 2");
  demir::test::WorldContext ctx(*world, rig.scenario, task, team.robots[0], {"r1_1"}, 0.05, false);
  auto exec = rig.type->start(task, ctx);
  int steps = 0;
  Progress p;
  do {
    ctx.refresh();
    p = exec->step(ctx);
    world->step(ctx.dt());
    ++steps;
    EXPECT_TRUE(p.in_place);
    if (steps == 20) {
      EXPECT_NEAR(p.fraction, 0.5, 1e-9);
    }
  } while (p.status == Progress::Status::running && steps < 1000);
  EXPECT_EQ(p.status, Progress::Status::achieved);
  EXPECT_EQ(steps, 40);  // 2 s of 0.05 s ticks
  EXPECT_DOUBLE_EQ(p.fraction, 1.0);
}

TEST(Work, CountsOnlyOnceTheCoalitionIsInPlace) {
  Rig rig;
  auto world = rig.loader.create<demir::WorldModel>("abstract", yaml("{}"));
  demir::Team team;
  team.robots.resize(1);
  team.robots[0].id = "a";
  world->setup(rig.scenario, team, 1);
  const auto task = work_task("duration: 1");
  demir::test::WorldContext ctx(*world, rig.scenario, task, team.robots[0], {"a", "b"}, 0.1, false);
  ctx.set_coalition_in_place(false);
  auto exec = rig.type->start(task, ctx);
  for (int i = 0; i < 50; ++i) {
    const auto p = exec->step(ctx);
    EXPECT_EQ(p.status, Progress::Status::running);
    EXPECT_TRUE(p.in_place);
    EXPECT_EQ(p.fraction, 0.0);
  }
  ctx.set_coalition_in_place(true);
  int steps = 0;
  while (exec->step(ctx).status == Progress::Status::running && steps < 100) ++steps;
  EXPECT_EQ(steps + 1, 10);  // 1 s of 0.1 s ticks, counted from the handshake on
}

TEST(Work, ZeroDurationIsAchievedOnArrival) {
  Rig rig;
  auto world = rig.loader.create<demir::WorldModel>("abstract", yaml("{}"));
  demir::Team team;
  team.robots.resize(1);
  team.robots[0].id = "a";
  world->setup(rig.scenario, team, 1);
  const auto task = work_task("duration: 0");
  demir::test::WorldContext ctx(*world, rig.scenario, task, team.robots[0], {"a"}, 0.1, false);
  EXPECT_EQ(rig.type->start(task, ctx)->step(ctx).status, Progress::Status::achieved);
}

TEST(Work, DrivesToItsLocationOnKinematicFirst) {
  Rig rig;
  auto world = rig.loader.create<demir::WorldModel>("kinematic", yaml("{}"));
  demir::Team team;
  team.robots.resize(1);
  team.robots[0].id = "a";
  team.robots[0].start = demir::Pose2{{1.0, 1.0}, M_PI};  // facing away
  world->setup(rig.scenario, team, 1);
  const auto task = work_task("{duration: 3, location: [2.0, 1.5]}");
  demir::test::WorldContext ctx(*world, rig.scenario, task, team.robots[0], {"a"}, 0.05, true);
  auto exec = rig.type->start(task, ctx);
  Progress p;
  double arrived = -1;
  for (int i = 0; i < 2000 && p.status == Progress::Status::running; ++i) {
    ctx.refresh();
    p = exec->step(ctx);
    if (p.in_place && arrived < 0) arrived = world->time();
    world->step(ctx.dt());
  }
  ASSERT_EQ(p.status, Progress::Status::achieved);
  // 14.9 s at full speed, less the last 2 cm of tolerance.
  const double straight = (std::hypot(1.0, 0.5) - 0.02) / 0.075;
  EXPECT_GT(arrived, straight);
  EXPECT_LT(arrived, straight + 1.0);  // plus a few ticks of turning
  EXPECT_LE(demir::distance(world->robot("a").pose.position, {2.0, 1.5}), 0.02);
  EXPECT_NEAR(world->time() - arrived, 3.0, 0.05 + 1e-9);
}

TEST(Work, IgnoresLocationWithoutSpace) {
  Rig rig;
  auto world = rig.loader.create<demir::WorldModel>("abstract", yaml("{}"));
  demir::Team team;
  team.robots.resize(1);
  team.robots[0].id = "a";
  world->setup(rig.scenario, team, 1);
  const auto task = work_task("{duration: 0.5, location: [4, 4]}");
  demir::test::WorldContext ctx(*world, rig.scenario, task, team.robots[0], {"a"}, 0.1, false);
  auto exec = rig.type->start(task, ctx);
  const auto first = exec->step(ctx);
  EXPECT_TRUE(first.in_place);
  EXPECT_EQ(first.status, Progress::Status::running);
  EXPECT_NE(exec->save().find("worked=0.1"), std::string::npos) << exec->save();
}

}  // namespace
