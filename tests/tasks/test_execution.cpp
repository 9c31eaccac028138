// Task executions driven through their real code path: the plugin's TaskExecution stepping a
// world plugin (kinematic, and box2d when built) via an ExecutionContext, as an agent would.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace {

using demir::Pose2;
using demir::Progress;
using demir::Vec2;
using demir::test::robot;
using demir::test::task;
using demir::test::yaml;

demir::WorldObject object(const std::string& id, const std::string& kind, Vec2 at, Vec2 size = {0.04, 0.04}, double mass = 0.05,
                          double friction = 0.5) {
  demir::WorldObject o;
  o.id = id;
  o.kind = kind;
  o.pose = Pose2{at, 0.0};
  o.size = size;
  o.mass = mass;
  o.friction = friction;
  return o;
}

demir::Zone zone(const std::string& id, Vec2 c, Vec2 size) {
  demir::Zone z;
  z.id = id;
  z.center = c;
  z.size = size;
  return z;
}

class Execution : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (!demir::test::has_plugin(loader_, demir::plugin::Kind::world_model, GetParam()))
      GTEST_SKIP() << "world plugin '" << GetParam() << "' is not built here";
  }
  std::shared_ptr<demir::TaskType> type(const std::string& id, const std::string& params = "{}") {
    return loader_.create<demir::TaskType>(id, yaml(params, "run.yaml"));
  }
  demir::test::Driver driver(const demir::Scenario& sc, const demir::Team& team, std::uint64_t seed = 1) {
    auto w = loader_.create<demir::WorldModel>(GetParam(), yaml("{}", "world.yaml"));
    return demir::test::Driver(w, sc, team, seed, GetParam() == "kinematic" ? 0.02 : 0.01);
  }
  [[nodiscard]] bool physical() const { return GetParam() != "kinematic"; }
  demir::PluginLoader loader_;
};

TEST_P(Execution, PickupGripsTheItem) {
  demir::Scenario sc;
  sc.objects = {object("a", "item", {1.5, 1.2})};
  auto d = driver(sc, {{robot("g", {{1.0, 1.0}, 2.0}, {"gripper"})}});
  const auto t = task("p", "pickup", "object: a");
  const auto out = d.run(*type("pickup"), t, {"g"}, 60.0);
  EXPECT_TRUE(out.all_achieved) << out.last.at("g").detail;
  EXPECT_EQ(d.world().robot("g").held, "a");
  EXPECT_DOUBLE_EQ(out.last.at("g").fraction, 1.0);
}

TEST_P(Execution, DeliverBringsTheItemIntoTheZone) {
  demir::Scenario sc;
  sc.objects = {object("a", "item", {1.0, 1.0})};
  sc.zones = {zone("dock", {2.0, 1.6}, {0.3, 0.3})};
  auto d = driver(sc, {{robot("g", {{0.6, 1.0}, 0.0}, {"gripper"})}});
  const auto out = d.run(*type("deliver"), task("d", "deliver", "object: a\ntarget: dock"), {"g"}, 90.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("g").detail;
  EXPECT_TRUE(sc.zones[0].contains(d.world().object_pose("a")->position)) << d.world().object_pose("a")->position.transpose();
  EXPECT_EQ(d.world().robot("g").held, "") << "the item must be let go";
}

TEST_P(Execution, DeliverToAPoint) {
  demir::Scenario sc;
  sc.objects = {object("a", "item", {1.0, 1.0})};
  auto d = driver(sc, {{robot("g", {{1.0, 0.6}, 1.57}, {"gripper"})}});
  const auto out = d.run(*type("deliver"), task("d", "deliver", "object: a\ntarget: [1.5, 2.0]\ntolerance: 0.05"), {"g"}, 90.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("g").detail;
  EXPECT_LE(demir::distance(d.world().object_pose("a")->position, {1.5, 2.0}), 0.05 + 0.01);
}

TEST_P(Execution, LocateDrivesToTheObject) {
  demir::Scenario sc;
  sc.objects = {object("a", "box", {2.0, 2.0}, {0.1, 0.1})};
  auto d = driver(sc, {{robot("r", {{1.0, 1.0}, 0.0})}});
  const auto out = d.run(*type("locate"), task("l", "locate", "object: a"), {"r"}, 60.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("r").detail;
  // Found within detect range of the rim, or seen by a camera (none here).
  EXPECT_LE(demir::distance(d.world().robot("r").pose.position, {2.0, 2.0}), 0.035 + 0.0707 + 0.05 + 0.01);
}

TEST_P(Execution, CleanCoversAtLeastNinetyPercentOfTheRegion) {
  demir::Scenario sc;
  sc.zones = {zone("room", {1.5, 1.5}, {0.6, 0.4})};
  auto d = driver(sc, {{robot("c", {{1.0, 1.0}, 0.0})}});
  const double lane = 0.07;
  const auto out = d.run(*type("clean"), task("c", "clean", "region: room\nlane_width: 0.07"), {"c"}, 200.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("c").detail;
  // Region cells of 1 cm; a cell is cleaned when the robot's footprint (lane wide) passed over it.
  const double cell = 0.01;
  std::set<std::pair<int, int>> cleaned;
  for (const auto& tick : out.poses) {
    const Vec2 p = tick.at("c").position;
    for (int dx = -5; dx <= 5; ++dx)
      for (int dy = -5; dy <= 5; ++dy) {
        const Vec2 q = p + Vec2(dx, dy) * cell;
        if (demir::distance(p, q) <= lane / 2 && sc.zones[0].contains(q))
          cleaned.insert({static_cast<int>(std::floor(q.x() / cell)), static_cast<int>(std::floor(q.y() / cell))});
      }
  }
  const double total = (0.6 / cell) * (0.4 / cell);
  EXPECT_GE(static_cast<double>(cleaned.size()) / total, 0.9) << cleaned.size() << " of " << total;
}

TEST_P(Execution, InspectGoesThereAndDwellsStandingStill) {
  demir::Scenario sc;
  auto d = driver(sc, {{robot("i", {{1.0, 1.0}, 0.0}, {"camera"})}});
  const auto out = d.run(*type("inspect"), task("i", "inspect", "location: [1.5, 1.3]\ndwell: 2"), {"i"}, 60.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("i").detail;
  EXPECT_LE(demir::distance(d.world().robot("i").pose.position, {1.5, 1.3}), 0.03 + 1e-6);
  ASSERT_GT(out.gathered_at, 0.0);
  EXPECT_GE(out.time - out.gathered_at, 2.0 - 0.03);
  // The last 2 s were spent still.
  const auto n = out.poses.size();
  const std::size_t still_ticks = static_cast<std::size_t>(1.5 / (physical() ? 0.01 : 0.02));
  ASSERT_GT(n, still_ticks);
  EXPECT_LT(demir::distance(out.poses[n - 1].at("i").position, out.poses[n - 1 - still_ticks].at("i").position), 0.005);
}

TEST_P(Execution, RemovedObjectFailsThePickup) {
  demir::Scenario sc;
  sc.objects = {object("a", "item", {2.5, 1.0})};
  auto d = driver(sc, {{robot("g", {{1.0, 1.0}, 0.0}, {"gripper"})}});
  auto& world = d.world();
  const auto out = d.run(*type("pickup"), task("p", "pickup", "object: a"), {"g"}, 60.0, true, [&](double now) {
    if (now >= 3.0) world.remove_object("a");
  });
  ASSERT_TRUE(out.any_failed);
  EXPECT_NE(out.last.at("g").detail.find("lost"), std::string::npos) << out.last.at("g").detail;
  EXPECT_LT(out.time, 4.0);
}

TEST_P(Execution, ARobotPressedAgainstTheWallIsStuckAndFails) {
  // The spot is on the wall: the robot's centre can never come within tolerance of it.
  demir::Scenario sc;
  auto d = driver(sc, {{robot("i", {{0.5, 1.0}, M_PI}, {"camera"})}});
  const auto out = d.run(*type("inspect", "stuck_time: 2"), task("i", "inspect", "location: [0.0, 1.0]\ndwell: 1"), {"i"}, 60.0);
  ASSERT_TRUE(out.any_failed);
  EXPECT_NE(out.last.at("i").detail.find("stuck"), std::string::npos) << out.last.at("i").detail;
  // About 0.47 m at up to 0.075 m/s (slowing near the goal), then 2 s still.
  EXPECT_GT(out.time, 2.0 + 0.4 / 0.075);
  EXPECT_LT(out.time, 40.0);
}

TEST_P(Execution, TheSameSeedGivesTheSameRun) {
  demir::Scenario sc;
  sc.objects = {object("a", "item", {1.0, 1.0})};
  sc.zones = {zone("dock", {2.0, 1.6}, {0.3, 0.3})};
  demir::Team team{{demir::test::unplaced("g", {"gripper"})}};  // placed from the seed
  auto once = [&] {
    auto d = driver(sc, team, 7);
    const auto out = d.run(*type("deliver"), task("d", "deliver", "object: a\ntarget: dock"), {"g"}, 120.0);
    return std::make_pair(out.time, d.world().object_pose("a")->position);
  };
  const auto a = once(), b = once();
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.second, b.second);
}

TEST_P(Execution, ABoxThatDoesNotMoveAsksForOneMoreRobot) {
  // On box2d a heavy box one robot cannot move; kinematic has no pushing, so any box stays put.
  demir::Scenario sc;
  sc.objects = {object("heavy", "box", {2.0, 2.0}, {0.2, 0.2}, 0.5, 0.15)};
  auto d = driver(sc, {{robot("a", {{1.6, 2.0}, 0.0}, {"push"})}});
  const auto out = d.run(*type("push", "stall_time: 3"), task("p", "push", "object: heavy\ntarget: [2.6, 2.0]"), {"a"}, 30.0);
  EXPECT_FALSE(out.any_failed) << out.last.at("a").detail;
  EXPECT_EQ(out.last.at("a").reqno_needed, 2) << out.last.at("a").detail;
  EXPECT_TRUE(out.last.at("a").in_place);
  EXPECT_LT(demir::distance(d.world().object_pose("heavy")->position, {2.0, 2.0}), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Worlds, Execution, ::testing::Values("kinematic", "box2d"));

// Physical pushing: only a world with pushing moves boxes.
class Pushing : public Execution {};

TEST_P(Pushing, OneRobotPushesALightBoxToTheTarget) {
  demir::Scenario sc;
  sc.objects = {object("light", "box", {2.0, 2.0}, {0.1, 0.1}, 0.05, 0.3)};
  auto d = driver(sc, {{robot("a", {{1.6, 1.9}, 0.0}, {"push"})}});
  const auto out = d.run(*type("push"), task("p", "push", "object: light\ntarget: [2.6, 2.2]"), {"a"}, 90.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("a").detail << " box at " << d.world().object_pose("light")->position.transpose();
  EXPECT_LE(demir::distance(d.world().object_pose("light")->position, {2.6, 2.2}), 0.05 + 1e-6);
}

// A camera-less robot's belief never sees the box move: it must track the box from its body.
// box2d only: on ode the dead-reckoned push stalls short of the target (docs/task_types.md).
class StalePushing : public Execution {};

TEST_P(StalePushing, WithBeliefsThatNeverUpdateTheBoxStillReachesTheTarget) {
  demir::Scenario sc;
  sc.objects = {object("light", "box", {2.0, 2.0}, {0.1, 0.1}, 0.05, 0.3)};
  auto d = driver(sc, {{robot("a", {{1.6, 1.9}, 0.0}, {"push"})}});
  d.stale_beliefs = true;
  const auto out = d.run(*type("push"), task("p", "push", "object: light\ntarget: [2.6, 2.2]"), {"a"}, 90.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("a").detail;
  // Ground truth, not the estimate: the box really is there (dead reckoning within 5 cm).
  EXPECT_LE(demir::distance(d.world().object_pose("light")->position, {2.6, 2.2}), 0.05 + 0.05)
      << d.world().object_pose("light")->position.transpose();
}

TEST_P(Pushing, WithBeliefsThatNeverUpdateDeliverReleasesTheItemInTheZone) {
  demir::Scenario sc;
  sc.objects = {object("a", "item", {1.0, 1.0})};
  sc.zones = {zone("dock", {2.0, 1.6}, {0.3, 0.3})};
  auto d = driver(sc, {{robot("g", {{0.6, 1.0}, 0.0}, {"gripper"})}});
  d.stale_beliefs = true;
  const auto out = d.run(*type("deliver"), task("d", "deliver", "object: a\ntarget: dock"), {"g"}, 90.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("g").detail;
  EXPECT_TRUE(sc.zones[0].contains(d.world().object_pose("a")->position)) << d.world().object_pose("a")->position.transpose();
}

// The heavy box, as the paper's Fig. 2 has it: two robots move it, one cannot (box2d's friction
// model is the one tuned for it; ode pushes the light box above).
class HeavyPushing : public Execution {};

TEST_P(HeavyPushing, TheHeavyBoxMovesOnlyWithTwoPushingTogether) {
  demir::Scenario sc;
  sc.objects = {object("heavy", "box", {2.0, 2.0}, {0.2, 0.2}, 0.5, 0.15)};
  // Sorted coalition order gives a the right-hand lane: start it on the right.
  auto d = driver(sc, {{robot("a", {{1.6, 1.7}, 0.5}, {"push"}), robot("b", {{1.5, 2.3}, -0.3}, {"push"})}});
  const auto t = task("p", "push", "object: heavy\ntarget: [2.6, 2.2]", 2);
  std::vector<double> moved_at;
  auto& world = d.world();
  const auto out = d.run(*type("push", "tolerance: 0.08"), t, {"a", "b"}, 120.0, true, [&](double now) {
    if (moved_at.empty() && demir::distance(world.object_pose("heavy")->position, {2.0, 2.0}) > 0.02) moved_at.push_back(now);
  });
  ASSERT_TRUE(out.all_achieved) << out.last.at("a").detail << " / " << out.last.at("b").detail << "; box at "
                                << d.world().object_pose("heavy")->position.transpose();
  // The box only started moving once both were behind it, pushing at once.
  ASSERT_FALSE(moved_at.empty());
  ASSERT_GT(out.gathered_at, 0.0);
  EXPECT_GE(moved_at.front(), out.gathered_at);
}


// `work` in a world where bodies collide (campaign box2d runs): a coalition cannot all stand
// within the tolerance of one point, and a teammate left standing where the last task ended is
// often in the straight line to the next. The campaign's time step (0.1 s) and speeds.
class Gathering : public Execution {
 protected:
  demir::test::Driver campaign_driver(const demir::Scenario& sc, const demir::Team& team) {
    // Wheels fast enough for 0.3 m/s, as the campaign raises them (0.3 / 0.0075 = 40 rad/s).
    const std::string params = GetParam() == "kinematic" ? "{}" : "{max_wheel_speed: 40}";
    auto w = loader_.create<demir::WorldModel>(GetParam(), yaml(params, "world.yaml"));
    return demir::test::Driver(w, sc, team, 1, 0.1);
  }
  static demir::RobotSpec fast(const std::string& id, Pose2 start) {
    auto r = robot(id, start);
    r.max_speed = 0.3;
    return r;
  }
};

TEST_P(Gathering, ACoalitionOfThreeGathersRoundTheWorkLocation) {
  demir::Scenario sc;
  auto d = campaign_driver(sc, {{fast("a", {{1.0, 1.0}, 0.0}), fast("b", {{3.0, 1.2}, M_PI}), fast("c", {{2.0, 2.6}, -1.5})}});
  const auto out = d.run(*type("work"), task("w", "work", "{duration: 2, location: [2.0, 1.5]}", 3), {"a", "b", "c"}, 60.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("a").detail << " / " << out.last.at("b").detail << " / " << out.last.at("c").detail;
  // Gathered soon after the slowest trip (about 1.5 m at 0.3 m/s), each within the room of three.
  EXPECT_GT(out.gathered_at, 0.0);
  EXPECT_LT(out.gathered_at, 10.0);
  for (const auto* id : {"a", "b", "c"})
    EXPECT_LE(demir::distance(d.world().robot(id).pose.position, {2.0, 1.5}), 0.02 + 2 * 3 * 0.035) << id;
  if (!physical()) {  // bodies that do not collide all reach the point itself
    for (const auto* id : {"a", "b", "c"}) EXPECT_LE(demir::distance(d.world().robot(id).pose.position, {2.0, 1.5}), 0.02) << id;
  }
}

TEST_P(Gathering, AMemberTurningOnTheSpotIsNotTakenForHeldOff) {
  // a starts within the room of two, 5 cm from the location and facing away: it turns round
  // (about 1.1 s at the default wheel speed) without moving, which is not being held off.
  demir::Scenario sc;
  auto d = driver(sc, {{robot("a", {{1.95, 1.5}, M_PI}), robot("b", {{3.0, 1.5}, M_PI})}});
  const auto out = d.run(*type("work", "settle_time: 0.5"), task("w", "work", "{duration: 1, location: [2.0, 1.5]}", 2), {"a", "b"}, 60.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("a").detail << " / " << out.last.at("b").detail;
  // It came to the point itself (b, arriving later, may push it off again where bodies collide).
  double closest = 1e9;
  for (const auto& tick : out.poses) closest = std::min(closest, demir::distance(tick.at("a").position, {2.0, 1.5}));
  EXPECT_LE(closest, 0.02);
}

TEST_P(Gathering, ARobotAloneStillNeedsTheTolerance) {
  // Alone, nothing of its own task stands at the location: a location nearer the wall than the
  // robot's radius is still failed as stuck, not taken for "as close as it gets".
  demir::Scenario sc;
  auto d = campaign_driver(sc, {{fast("a", {{1.0, 1.0}, 0.0})}});
  const auto out = d.run(*type("work", "stuck_time: 2"), task("w", "work", "{duration: 1, location: [4.99, 1.0]}"), {"a"}, 60.0);
  ASSERT_TRUE(out.any_failed);
  EXPECT_EQ(out.last.at("a").detail, "stuck on the way to the work location");
}

TEST_P(Gathering, ARobotGoesRoundATeammateStandingInTheWay) {
  // b stands (idle, in no coalition) on the straight line from a to its location.
  demir::Scenario sc;
  auto d = campaign_driver(sc, {{fast("a", {{1.0, 1.0}, M_PI / 2}), fast("b", {{1.0, 1.4}, 0.0})}});
  const auto out = d.run(*type("work"), task("w", "work", "{duration: 1, location: [1.0, 2.5]}"), {"a"}, 60.0);
  ASSERT_TRUE(out.all_achieved) << out.last.at("a").detail;
  EXPECT_LE(demir::distance(d.world().robot("a").pose.position, {1.0, 2.5}), 0.02);
  EXPECT_LT(out.time, 20.0);
  // Round it, not through it: b was not shoved out of the way.
  EXPECT_LT(demir::distance(d.world().robot("b").pose.position, {1.0, 1.4}), 0.02) << d.world().robot("b").pose.position.transpose();
}

INSTANTIATE_TEST_SUITE_P(Worlds, Gathering, ::testing::Values("kinematic", "box2d", "ode"));

INSTANTIATE_TEST_SUITE_P(Worlds, Pushing, ::testing::Values("box2d", "ode"));
INSTANTIATE_TEST_SUITE_P(Worlds, HeavyPushing, ::testing::Values("box2d"));
INSTANTIATE_TEST_SUITE_P(Worlds, StalePushing, ::testing::Values("box2d"));

}  // namespace
