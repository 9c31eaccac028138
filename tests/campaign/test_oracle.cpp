// The achievability oracle on hand-written logs, and its verdicts: each way a run can end
// against what the surviving robots can still staff.
#include <demir/campaign/oracle.hpp>

#include <gtest/gtest.h>

#include <sstream>

namespace {

using demir::campaign::achievability;
using demir::campaign::Ending;
using demir::campaign::oracle_violations;

demir::Task task(std::string id, std::vector<demir::Slot> slots, std::vector<std::string> deps = {}, double reqcs = 0) {
  demir::Task t;
  t.id = std::move(id);
  t.type = "work";
  t.slots = std::move(slots);
  t.deps = std::move(deps);
  t.reqcs = reqcs;
  return t;
}

demir::Slot slot(std::vector<std::string> caps, int count = 1) {
  demir::Slot s;
  s.capabilities = std::move(caps);
  s.count = count;
  return s;
}

demir::RobotSpec robot(std::string id, std::vector<std::string> caps, double capacity = 1e9) {
  demir::RobotSpec r;
  r.id = std::move(id);
  r.capabilities = std::move(caps);
  r.capacity = capacity;
  return r;
}

// look needs a camera (r1 only); lift needs two grippers (r2, r3), after look.
struct Fixture {
  demir::Mission mission;
  demir::Team team;
  Fixture() {
    mission.add(task("look", {slot({"camera"})}));
    mission.add(task("lift", {slot({"gripper"}, 2)}, {"look"}));
    mission.index();
    team.robots = {robot("r1", {"camera"}), robot("r2", {"gripper"}), robot("r3", {"gripper"})};
  }
  demir::campaign::Achievability check(const std::string& log,
                                       const std::map<std::string, std::vector<std::string>>& caps = {}) const {
    std::istringstream in(log);
    return achievability(in, mission, team, caps);
  }
};

TEST(Oracle, WithoutFailuresAStaffableMissionIsAchievable) {
  const auto a = Fixture().check(R"({"t":0,"type":"task_started","task":"look","robots":["r1"]})");
  EXPECT_TRUE(a.achievable);
  EXPECT_TRUE(a.failed.empty());
  EXPECT_EQ(a.open, (std::vector<std::string>{"look", "lift"}));
  EXPECT_TRUE(a.unstaffable.empty());
}

TEST(Oracle, TheOnlyCameraFailingBeforeItsTaskMakesTheMissionUnachievable) {
  const auto a = Fixture().check(R"({"t":0,"type":"task_started","task":"look","robots":["r1"]}
{"t":2.5,"type":"robot_failed","robots":["r1"]})");
  EXPECT_FALSE(a.achievable);
  EXPECT_EQ(a.failed, (std::vector<std::string>{"r1"}));
  EXPECT_DOUBLE_EQ(a.last_failure, 2.5);
  EXPECT_EQ(a.unstaffable, (std::vector<std::string>{"look"}));
}

TEST(Oracle, ATaskAchievedBeforeTheFailureNeedsNoSurvivor) {
  const auto a = Fixture().check(R"({"t":0,"type":"task_started","task":"look","robots":["r1"]}
{"t":2,"type":"task_achieved","task":"look","robots":["r1"]}
{"t":2.5,"type":"robot_failed","robots":["r1"]})");
  EXPECT_TRUE(a.achievable);
  EXPECT_EQ(a.open, (std::vector<std::string>{"lift"}));
}

TEST(Oracle, OneGripperLeftCannotLift) {
  const auto a = Fixture().check(R"({"t":2,"type":"task_achieved","task":"look","robots":["r1"]}
{"t":3,"type":"robot_failed","robots":["r3"]})");
  EXPECT_FALSE(a.achievable);
  EXPECT_EQ(a.unstaffable, (std::vector<std::string>{"lift"}));
}

TEST(Oracle, AReqnoRaisedAtRunTimeCounts) {
  Fixture f;
  f.team.robots.push_back(robot("r4", {"gripper"}));
  std::istringstream in(R"({"t":1,"type":"reqno_changed","task":"lift","reqno":3,"previous":2,"robots":["r2"]}
{"t":3,"type":"robot_failed","robots":["r4"]})");
  const auto a = achievability(in, f.mission, f.team);
  EXPECT_FALSE(a.achievable);
  EXPECT_EQ(a.unstaffable, (std::vector<std::string>{"lift"}));
}

TEST(Oracle, CapacitySpentBeforeTheFailureIsGone) {
  demir::Mission m;
  m.add(task("a", {slot({})}, {}, 6));
  m.add(task("b", {slot({})}, {}, 6));
  m.index();
  demir::Team team;
  team.robots = {robot("r1", {}, 10), robot("r2", {}, 10)};
  // r1 spent 6 of its 10 on a; r2 fails: nobody alive has 6 left for b.
  std::istringstream in(R"({"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":2,"type":"robot_failed","robots":["r2"]})");
  const auto a = achievability(in, m, team);
  EXPECT_FALSE(a.achievable);
  EXPECT_EQ(a.unstaffable, (std::vector<std::string>{"b"}));
}

TEST(Oracle, TwoSlotsAreMatchedNotFilledGreedily) {
  // Issue 14: slots [x], [y]; r1 has x and y, r2 only x. Either team order can staff it.
  for (const bool swapped : {false, true}) {
    demir::Mission m;
    m.add(task("t", {slot({"x"}), slot({"y"})}));
    m.index();
    demir::Team team;
    team.robots = {robot("r1", {"x", "y"}), robot("r2", {"x"}), robot("r3", {})};
    if (swapped) std::swap(team.robots[0], team.robots[1]);
    std::istringstream in(R"({"t":1,"type":"robot_failed","robots":["r3"]})");
    EXPECT_TRUE(achievability(in, m, team).achievable) << "swapped " << swapped;
  }
}

TEST(Oracle, ATaskTypesCapabilitiesAreRequiredOfEveryMember) {
  const auto a = Fixture().check(R"({"t":1,"type":"robot_failed","robots":["r2"]})", {{"work", {"camera"}}});
  EXPECT_FALSE(a.achievable);  // lift now needs grippers with cameras
  EXPECT_EQ(a.unstaffable, (std::vector<std::string>{"lift"}));
}

TEST(OracleVerdict, AchievedExactlyWhenAchievable) {
  demir::campaign::Achievability yes, no;
  no.achievable = false;
  no.unstaffable = {"look"};
  EXPECT_TRUE(oracle_violations(yes, Ending{true, "achieved", 10}, 100).empty());
  EXPECT_TRUE(oracle_violations(no, Ending{false, "unachievable: no robots left for look", 3}, 100).empty());

  const auto limit = oracle_violations(yes, Ending{false, "time limit", 100}, 100);
  ASSERT_EQ(limit.size(), 1u);
  EXPECT_EQ(limit[0].rfind("time_limit: ", 0), 0u) << limit[0];

  const auto gave_up = oracle_violations(yes, Ending{false, "unachievable: no robots left for look", 3}, 100);
  ASSERT_EQ(gave_up.size(), 1u);
  EXPECT_EQ(gave_up[0].rfind("gave_up: ", 0), 0u) << gave_up[0];

  const auto false_success = oracle_violations(no, Ending{true, "achieved", 10}, 100);
  ASSERT_EQ(false_success.size(), 1u);
  EXPECT_EQ(false_success[0].rfind("achieved_unachievable: ", 0), 0u);
  EXPECT_NE(false_success[0].find("look"), std::string::npos);

  const auto undetected = oracle_violations(no, Ending{false, "time limit", 100}, 100);
  ASSERT_EQ(undetected.size(), 1u);
  EXPECT_EQ(undetected[0].rfind("undetected: ", 0), 0u);
}

}  // namespace
