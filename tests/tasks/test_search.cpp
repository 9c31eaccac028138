// The search for a lost item (planning/item_search.hpp through pickup and deliver), on the
// engines: the robot believes the item where the mission declared it (no camera), but the world
// has it elsewhere; it must find it with its IR sensors and grip it where it really is.
#include "harness.hpp"

#include <demir/execution/world_execution_context.hpp>

#include <gtest/gtest.h>

#include <functional>
#include <iostream>

namespace {

using demir::Pose2;
using demir::Progress;
using demir::Vec2;
using demir::test::robot;
using demir::test::task;
using demir::test::yaml;

demir::WorldObject item(const std::string& id, Vec2 at) {
  demir::WorldObject o;
  o.id = id;
  o.kind = "item";
  o.pose = Pose2{at, 0.0};
  return o;
}

struct SearchRun {
  Progress last;
  bool searched{false};
  std::string saved;
  double time{0.0};
  demir::RobotState robot;  // at the end, from the world
};

class Search : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!demir::test::has_plugin(loader_, demir::plugin::Kind::world_model, GetParam()))
      GTEST_SKIP() << "world plugin '" << GetParam() << "' is not built here";
  }
  // `truth` builds the world; the robot's beliefs are `believed` (what the mission declared).
  SearchRun search(const demir::Scenario& truth, const demir::Scenario& believed, const demir::Task& t, const std::string& type_params,
          double limit, const std::function<void(demir::WorldModel&, double)>& on_tick = {}) {
    auto world = loader_.create<demir::WorldModel>(GetParam(), yaml("{}", "world.yaml"));
    demir::Team team{{robot("g", {{0.5, 1.0}, 0.0}, {"gripper"})}};
    world->setup(truth, team, 1);
    const auto type = loader_.create<demir::TaskType>(t.type, yaml(type_params, "run.yaml"));
    demir::ScenarioView view(believed);
    demir::WorldExecutionContext ctx(view, t, team.robots[0], {"g"}, 0.01, world.get());
    ctx.refresh();
    auto ex = type->start(t, ctx);
    SearchRun r;
    while (world->time() < limit) {
      ctx.refresh();
      r.last = ex->step(ctx);
      if (r.last.detail.rfind("searching", 0) == 0) r.searched = true;
      if (r.last.status != Progress::Status::running) break;
      world->step(0.01);
      if (on_tick) on_tick(*world, world->time());
    }
    r.saved = ex->save();
    r.time = world->time();
    r.robot = world->robot("g");
    return r;
  }
  demir::PluginLoader loader_;
};

TEST_P(Search, AnItemMovedAwayIsFoundAndGrippedWhereItReallyIs) {
  demir::Scenario truth, believed;
  truth.objects = {item("a", {1.3, 1.25})};  // 0.39 m from where it is believed
  believed.objects = {item("a", {1.0, 1.0})};
  const auto r = search(truth, believed, task("p", "pickup", "object: a"), "{}", 120.0);
  ASSERT_EQ(r.last.status, Progress::Status::achieved) << r.last.detail << " at t = " << r.time << " (" << r.saved << ")";
  EXPECT_TRUE(r.searched) << "found without searching: the test did not exercise the search";
  EXPECT_EQ(r.robot.held, "a");
  EXPECT_LT(demir::distance(r.robot.pose.position, {1.3, 1.25}), 0.1) << "gripped where it really is";
  EXPECT_EQ(r.saved.find("candidates=0"), std::string::npos) << r.saved;
  std::cout << "  found after " << r.time << " s (" << r.saved << ")\n";
}

TEST_P(Search, AnotherItemWhereOursWasBelievedIsTriedAndPassedOver) {
  // A decoy lies exactly where our item was believed: the grip there fails, the search goes on.
  demir::Scenario truth, believed;
  truth.objects = {item("a", {1.2, 0.75}), item("decoy", {1.0, 1.0})};
  believed.objects = {item("a", {1.0, 1.0}), item("decoy", {1.0, 1.0})};
  const auto r = search(truth, believed, task("d", "deliver", "object: a\ntarget: [2.0, 1.0]"), "{}", 180.0);
  ASSERT_EQ(r.last.status, Progress::Status::achieved) << r.last.detail << " at t = " << r.time << " (" << r.saved << ")";
  EXPECT_TRUE(r.searched);
  EXPECT_TRUE(r.robot.held.empty()) << "released at the target";
  std::cout << "  delivered after " << r.time << " s (" << r.saved << ")\n";
}

TEST_P(Search, AnItemThatIsNowhereNearFailsOnceTheSearchIsExhausted) {
  demir::Scenario truth, believed;
  truth.objects = {item("a", {3.0, 3.0})};  // far outside a 0.3 m search
  believed.objects = {item("a", {1.0, 1.0})};
  const auto r = search(truth, believed, task("p", "pickup", "object: a"), "{search_radius: 0.3}", 120.0);
  ASSERT_EQ(r.last.status, Progress::Status::failed) << r.last.detail;
  EXPECT_NE(r.last.detail.find("could not find 'a'"), std::string::npos) << r.last.detail;
  EXPECT_TRUE(r.searched);
  EXPECT_LT(r.time, 60.0);
}

TEST_P(Search, WithoutASearchTheGripFailsWhereItWasBelieved) {
  demir::Scenario truth, believed;
  truth.objects = {item("a", {1.3, 1.25})};
  believed.objects = {item("a", {1.0, 1.0})};
  const auto r = search(truth, believed, task("p", "pickup", "object: a"), "{search_candidates: 0}", 60.0);
  ASSERT_EQ(r.last.status, Progress::Status::failed) << r.last.detail;
  EXPECT_NE(r.last.detail.find("could not find 'a'"), std::string::npos) << r.last.detail;
}

INSTANTIATE_TEST_SUITE_P(Worlds, Search, ::testing::Values("box2d", "ode"));

}  // namespace
