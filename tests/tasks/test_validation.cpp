// The Table I task types and cost functions through the plugin loader: manifests, default cost
// functions, required capabilities, and relinfo refused at the offending key's line and column.
#include "harness.hpp"

#include <demir/interfaces/cost_function.hpp>

#include <gtest/gtest.h>

namespace {

using demir::test::task;
using demir::test::yaml;

demir::Scenario scenario() {
  demir::Scenario s;
  demir::WorldObject item;
  item.id = "item_a";
  item.kind = "item";
  item.pose = demir::Pose2{{1.0, 1.0}, 0.0};
  demir::WorldObject box;
  box.id = "box_a";
  box.kind = "box";
  box.size = {0.2, 0.2};
  box.pose = demir::Pose2{{2.0, 2.0}, 0.0};
  s.objects = {item, box};
  demir::Zone dock;
  dock.id = "dock";
  dock.center = {2.5, 2.5};
  dock.size = {0.4, 0.4};
  s.zones = {dock};
  return s;
}

class TaskTypes : public ::testing::Test {
 protected:
  std::shared_ptr<demir::TaskType> type(const std::string& id, const std::string& params = "{}") {
    return loader_.create<demir::TaskType>(id, yaml(params, "run.yaml"));
  }
  // The error validate() throws for `relinfo`; fails the test when it throws nothing.
  demir::InputError refusal(const std::string& id, const std::string& relinfo) {
    const auto t = type(id);
    try {
      t->validate(task("t", id, relinfo), sc_);
    } catch (const demir::InputError& e) {
      return e;
    }
    ADD_FAILURE() << id << " accepted: " << relinfo;
    return demir::InputError("accepted");
  }
  demir::PluginLoader loader_;
  demir::Scenario sc_ = scenario();
};

TEST_F(TaskTypes, EachLoadsWithItsDefaultCostFunctionAndCapabilities) {
  const std::map<std::string, std::pair<std::string, std::vector<std::string>>> expect{
      {"locate", {"time-to-reach", {}}},          {"pickup", {"time-to-reach", {"gripper"}}},
      {"deliver", {"time-to-transport", {"gripper"}}}, {"push", {"time-to-transport", {}}},
      {"clean", {"time-to-cover", {}}},           {"inspect", {"time-to-reach", {"camera"}}}};
  for (const auto& [id, e] : expect) {
    const auto t = type(id);
    EXPECT_EQ(t->default_cost_function(), e.first) << id;
    EXPECT_EQ(t->required_capabilities(), e.second) << id;
    // The named cost function exists and loads.
    EXPECT_NE(loader_.create<demir::CostFunction>(e.first, yaml("{}")), nullptr) << id;
  }
}

TEST_F(TaskTypes, GoodRelinfoIsAccepted) {
  EXPECT_NO_THROW(type("locate")->validate(task("t", "locate", "object: box_a"), sc_));
  EXPECT_NO_THROW(type("pickup")->validate(task("t", "pickup", "object: item_a"), sc_));
  EXPECT_NO_THROW(type("deliver")->validate(task("t", "deliver", "object: item_a\ntarget: dock"), sc_));
  EXPECT_NO_THROW(type("deliver")->validate(task("t", "deliver", "object: item_a\ntarget: [3, 1]\ntolerance: 0.1"), sc_));
  EXPECT_NO_THROW(type("push")->validate(task("t", "push", "object: box_a\ntarget: [4, 2]"), sc_));
  EXPECT_NO_THROW(type("clean")->validate(task("t", "clean", "region: dock\nlane_width: 0.1"), sc_));
  EXPECT_NO_THROW(type("clean")->validate(task("t", "clean", "region: {center: [1, 1], size: [0.5, 0.5]}"), sc_));
  EXPECT_NO_THROW(type("inspect")->validate(task("t", "inspect", "region: dock\ndwell: 3"), sc_));
  EXPECT_NO_THROW(type("inspect")->validate(task("t", "inspect", "location: [1, 2]\ndwell: 0"), sc_));
}

TEST_F(TaskTypes, UnknownObjectIsRefusedAtItsValueWithTheNearestId) {
  const auto e = refusal("pickup", "object: itme_a");
  EXPECT_EQ(e.where().file, "mission.yaml");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 9);
  EXPECT_NE(e.message().find("no object 'itme_a'"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("did you mean 'item_a'"), std::string::npos) << e.message();
}

TEST_F(TaskTypes, WrongKindOfObjectIsRefused) {
  const auto e = refusal("pickup", "object: box_a");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_NE(e.message().find("is a 'box', expected 'item'"), std::string::npos) << e.message();
}

TEST_F(TaskTypes, UnknownZoneTargetIsRefusedOnItsLine) {
  const auto e = refusal("deliver", "object: item_a\ntarget: dok");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 9);
  EXPECT_NE(e.message().find("did you mean 'dock'"), std::string::npos) << e.message();
}

TEST_F(TaskTypes, TargetOutsideTheArenaIsRefused) {
  const auto e = refusal("push", "object: box_a\ntarget: [7, 1]");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("outside the arena"), std::string::npos) << e.message();
}

TEST_F(TaskTypes, MissingRequiredKeysAreNamed) {
  EXPECT_NE(refusal("deliver", "object: item_a").message().find("'target'"), std::string::npos);
  EXPECT_NE(refusal("locate", "{}").message().find("'object'"), std::string::npos);
  EXPECT_NE(refusal("clean", "lane_width: 0.1").message().find("'region'"), std::string::npos);
  EXPECT_NE(refusal("inspect", "region: dock").message().find("'dwell'"), std::string::npos);
}

TEST_F(TaskTypes, TyposInRelinfoKeysAreRefusedWithTheNearestKey) {
  const auto e = refusal("clean", "region: dock\nlane_widht: 0.1");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("lane_width"), std::string::npos) << e.message();
}

TEST_F(TaskTypes, BadRegionsAreRefused) {
  auto e = refusal("clean", "region: {center: [1, 1], size: [0, 0.5]}");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_NE(e.message().find("> 0"), std::string::npos) << e.message();
  e = refusal("clean", "region: {center: [4.9, 1], size: [0.5, 0.5]}");
  EXPECT_NE(e.message().find("leaves the arena"), std::string::npos) << e.message();
  e = refusal("clean", "region: [1, 2]");
  EXPECT_NE(e.message().find("zone id or {center"), std::string::npos) << e.message();
  e = refusal("clean", "region: dock\nlane_width: 0");
  EXPECT_EQ(e.where().line, 2);
}

TEST_F(TaskTypes, InspectNeedsExactlyOneOfRegionAndLocation) {
  EXPECT_NE(refusal("inspect", "dwell: 1").message().find("exactly one"), std::string::npos);
  EXPECT_NE(refusal("inspect", "dwell: 1\nregion: dock\nlocation: [1, 1]").message().find("exactly one"), std::string::npos);
  const auto e = refusal("inspect", "dwell: -1\nlocation: [1, 1]");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 8);
}

TEST_F(TaskTypes, PluginParamsAreCheckedToo) {
  try {
    (void)type("push", "stall_tme: 3");
    ADD_FAILURE() << "accepted a typo";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(e.where().file, "run.yaml");
    EXPECT_NE(e.message().find("stall_time"), std::string::npos) << e.message();
  }
  EXPECT_THROW((void)type("clean", "lane_width: 0"), demir::InputError);
  EXPECT_THROW((void)loader_.create<demir::CostFunction>("time-to-reach", yaml("planner: dijkstra")), demir::InputError);
  EXPECT_THROW((void)loader_.create<demir::CostFunction>("time-to-transport", yaml("transport_speed: 2")), demir::InputError);
}

TEST_F(TaskTypes, LocationsAndDurationsFollowTheWorldView) {
  const demir::ScenarioView view(sc_);
  const auto deliver = type("deliver");
  const auto t = task("t", "deliver", "object: item_a\ntarget: dock");
  EXPECT_EQ(*deliver->start_location(t, view), demir::Vec2(1.0, 1.0));
  EXPECT_EQ(*deliver->final_location(t, view), demir::Vec2(2.5, 2.5));
  EXPECT_NEAR(deliver->estimated_duration(t, view), std::sqrt(2.0) * 1.5 / 0.075, 1e-9);
  const demir::ScenarioView flat(sc_, 0.0, false);  // a world without space
  EXPECT_FALSE(deliver->start_location(t, flat));
  EXPECT_DOUBLE_EQ(deliver->estimated_duration(t, flat), 0.0);
  const auto inspect = type("inspect");
  EXPECT_DOUBLE_EQ(inspect->estimated_duration(task("i", "inspect", "region: dock\ndwell: 4"), view), 4.0);
}

// deliver and push begin where their object is now and end at their target (planning's
// object_start / target_end); a world without space, or an object gone, has no location.
TEST_F(TaskTypes, ObjectMovingTypesBeginAtTheObjectAndEndAtTheTarget) {
  for (const auto& [id, object] : {std::pair{"deliver", "item_a"}, std::pair{"push", "box_a"}}) {
    SCOPED_TRACE(id);
    const auto t = type(id);
    const demir::ScenarioView here(sc_);
    const auto to_zone = task("t", id, std::string("object: ") + object + "\ntarget: dock");
    const auto to_point = task("t", id, std::string("object: ") + object + "\ntarget: [0.5, 3.0]");
    const auto start = t->start_location(to_zone, here);
    ASSERT_TRUE(start);
    EXPECT_EQ(*start, sc_.object(object)->pose->position);
    EXPECT_EQ(t->final_location(to_zone, here), std::optional<demir::Vec2>(demir::Vec2(2.5, 2.5)));
    EXPECT_EQ(t->final_location(to_point, here), std::optional<demir::Vec2>(demir::Vec2(0.5, 3.0)));
    const demir::ScenarioView no_space(sc_, 0.0, false);
    EXPECT_FALSE(t->start_location(to_zone, no_space));
    EXPECT_FALSE(t->final_location(to_zone, no_space));
    demir::Scenario gone = sc_;
    gone.objects.clear();
    EXPECT_FALSE(t->start_location(to_zone, demir::ScenarioView(gone)));
  }
}

}  // namespace
