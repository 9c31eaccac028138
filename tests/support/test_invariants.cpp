// The invariant checker on hand-written logs: a correct run passes, and each invariant broken
// once is reported once, at the right line.
#include "support/invariants.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace {

using demir::test::check_invariants;
using demir::test::Violation;

demir::Task task(std::string id, std::vector<demir::Slot> slots, std::vector<std::string> deps = {}) {
  demir::Task t;
  t.id = std::move(id);
  t.type = "work";
  t.slots = std::move(slots);
  t.deps = std::move(deps);
  return t;
}

demir::Slot slot(std::vector<std::string> caps, int count) {
  demir::Slot s;
  s.capabilities = std::move(caps);
  s.count = count;
  return s;
}

demir::RobotSpec robot(std::string id, std::vector<std::string> caps) {
  demir::RobotSpec r;
  r.id = std::move(id);
  r.capabilities = std::move(caps);
  return r;
}

// a → b; b needs one R1 and one R2 robot; c needs any one robot.
struct Fixture {
  demir::Mission mission;
  demir::Team team;
  Fixture() {
    mission.add(task("a", {slot({"R1"}, 1)}));
    mission.add(task("b", {slot({"R1"}, 1), slot({"R2"}, 1)}, {"a"}));
    mission.add(task("c", {slot({}, 1)}));
    mission.index();
    team.robots = {robot("r1", {"R1"}), robot("r2", {"R2"}), robot("r3", {"R1", "R2"}), robot("r4", {"R1"})};
  }
  std::vector<Violation> check(const std::string& log, double window = 1.0) const {
    std::istringstream in(log);
    return check_invariants(in, mission, team, {window});
  }
};

constexpr const char* kGood = R"({"t":0,"type":"auction_opened","task":"a","robots":["r1"],"reqno":1,"cost":1}
{"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0,"type":"task_started","task":"c","robots":["r2"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":1,"type":"task_started","task":"b","robots":["r1","r3"]}
{"t":2,"type":"task_achieved","task":"c","robots":["r2"]}
{"t":3,"type":"task_achieved","task":"b","robots":["r1","r3"]}
{"t":3,"type":"mission_end","achieved":true,"reason":"all achieved"}
)";

void expect_one(const std::vector<Violation>& v, const std::string& invariant, int line) {
  ASSERT_EQ(v.size(), 1u) << demir::test::format_violations(v);
  EXPECT_EQ(v[0].invariant, invariant) << v[0].message;
  EXPECT_EQ(v[0].line, line) << v[0].message;
}

TEST(Invariants, CorrectRunPasses) {
  Fixture f;
  const auto v = f.check(kGood);
  EXPECT_TRUE(v.empty()) << demir::test::format_violations(v);
}

TEST(Invariants, ReadsAFile) {
  Fixture f;
  const std::string path = ::testing::TempDir() + "/events.jsonl";
  std::ofstream(path) << kGood;
  EXPECT_TRUE(check_invariants(path, f.mission, f.team).empty());
  EXPECT_THROW(check_invariants(path + ".missing", f.mission, f.team), std::runtime_error);
}

TEST(Invariants, StartBeforePredecessorAchieved) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0,"type":"task_started","task":"b","robots":["r2","r3"]}
)"),
             "precedence", 2);
}

TEST(Invariants, RobotInTwoTasks) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0.5,"type":"task_started","task":"c","robots":["r1"]}
)"),
             "exclusive", 2);
}

TEST(Invariants, LeavingATaskFreesTheRobot) {
  Fixture f;
  const auto v = f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0.5,"type":"task_stopped","task":"a","robots":["r1"],"reason":"yield"}
{"t":0.5,"type":"task_started","task":"c","robots":["r1"]}
{"t":0.6,"type":"robot_failed","robots":["r1"]}
{"t":0.7,"type":"task_started","task":"a","robots":["r4"]}
)");
  EXPECT_TRUE(v.empty()) << demir::test::format_violations(v);
}

TEST(Invariants, CoalitionCannotFillSlots) {
  Fixture f;
  // Two R1 robots for b, which needs an R2 robot too; the size is right, the matching is not.
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r3"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r3"]}
{"t":1,"type":"task_started","task":"b","robots":["r1","r4"]}
)"),
             "slots", 3);
}

TEST(Invariants, SlotMatchingNeedsAugmentingPaths) {
  Fixture f;
  // r3 could take either slot of b: a greedy choice of r3 for R1 would leave R2 to nobody.
  const auto v = f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r4"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r4"]}
{"t":1,"type":"task_started","task":"b","robots":["r3","r1"]}
)");
  EXPECT_TRUE(v.empty()) << demir::test::format_violations(v);
}

TEST(Invariants, WrongCoalitionSizeAndReqnoChange) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"c","robots":["r1","r2"]}
)"),
             "slots", 1);
  const auto v = f.check(R"({"t":0,"type":"reqno_changed","task":"c","reqno":2,"previous":1,"robots":["r1"]}
{"t":0,"type":"task_started","task":"c","robots":["r1","r2"]}
)");
  EXPECT_TRUE(v.empty()) << demir::test::format_violations(v);
}

TEST(Invariants, TwoCoalitionsLongerThanTheWindow) {
  Fixture f;
  const std::string log = R"({"t":0,"type":"task_started","task":"c","robots":["r1"]}
{"t":0.2,"type":"task_started","task":"c","robots":["r2"]}
{"t":0.9,"type":"auction_opened","task":"a","robots":["r3"],"reqno":1,"cost":1}
{"t":1.5,"type":"task_stopped","task":"c","robots":["r2"],"reason":"conflict"}
)";
  expect_one(f.check(log, 1.0), "duplicate", 4);
  EXPECT_TRUE(f.check(log, 2.0).empty());  // resolved within a 2 s window
}

TEST(Invariants, AFailedRobotIsNeverCredited) {
  Fixture f;
  // r4 fails while it works on b with r3; the coalition is stopped in time, but then achieves b
  // with r4 still named.
  const std::string log = R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":1,"type":"task_started","task":"b","robots":["r2","r4"]}
{"t":2,"type":"robot_failed","robots":["r4"]}
{"t":2.5,"type":"task_achieved","task":"b","robots":["r2","r4"]}
)";
  const auto v = f.check(log);
  ASSERT_EQ(v.size(), 2u) << demir::test::format_violations(v);
  EXPECT_EQ(v[0].invariant, "credited");
  EXPECT_EQ(v[0].line, 5);
  EXPECT_EQ(v[1].invariant, "short");  // and the coalition worked without it
  // Within the grace (its confirmation was in flight when it failed) it may still be credited.
  std::istringstream in(log);
  demir::test::InvariantOptions o;
  o.credit_grace = 0.5;
  EXPECT_TRUE(check_invariants(in, f.mission, f.team, o).empty());
}

TEST(Invariants, ACoalitionShortOfItsSlotsStopsWithinTheDetectionWindow) {
  Fixture f;
  const std::string head = R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":1,"type":"task_started","task":"b","robots":["r2","r4"]}
{"t":2,"type":"robot_failed","robots":["r4"]}
)";
  auto check = [&](const std::string& log, double window) {
    std::istringstream in(log);
    demir::test::InvariantOptions o;
    o.detection_window = window;
    return check_invariants(in, f.mission, f.team, o);
  };
  // Stopped 3 s after the failure: fine with a 5 s window, too late with a 2 s one.
  const std::string stopped = head + R"({"t":5,"type":"task_stopped","task":"b","robots":["r2","r4"],"reason":"member lost: r4"}
{"t":6,"type":"task_started","task":"b","robots":["r2","r1"]}
)";
  EXPECT_TRUE(check(stopped, 5.0).empty()) << demir::test::format_violations(check(stopped, 5.0));
  expect_one(check(stopped, 2.0), "short", 5);
  // Never stopped: reported once, at the first event past the window.
  const std::string never = head + R"({"t":3,"type":"auction_opened","task":"c","robots":["r1"],"reqno":1,"cost":1}
{"t":9,"type":"auction_opened","task":"c","robots":["r1"],"reqno":1,"cost":1}
{"t":10,"type":"auction_opened","task":"c","robots":["r1"],"reqno":1,"cost":1}
)";
  expect_one(check(never, 5.0), "short", 6);
  // A robot failing outside every coalition leaves none short.
  std::istringstream in(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":1,"type":"robot_failed","robots":["r2"]}
{"t":9,"type":"task_achieved","task":"a","robots":["r1"]}
)");
  EXPECT_TRUE(check_invariants(in, f.mission, f.team).empty());
}

// Its leader failing too while the coalition is short: the survivors need the window again to
// notice that failure (campaign run545: the leader died before it noticed the first one).
TEST(Invariants, ASecondMemberFailingRestartsTheDetectionWindow) {
  Fixture f;
  const std::string head = R"({"t":0,"type":"reqno_changed","task":"c","reqno":3}
{"t":0,"type":"task_started","task":"c","robots":["r1","r2","r3"]}
{"t":2,"type":"robot_failed","robots":["r3"]}
)";
  const std::string stop = R"({"t":9,"type":"task_stopped","task":"c","robots":["r1","r2"],"reason":"member lost"}
)";
  auto check = [&](const std::string& log) {
    std::istringstream in(log);
    demir::test::InvariantOptions o;
    o.detection_window = 5.0;
    return check_invariants(in, f.mission, f.team, o);
  };
  expect_one(check(head + stop), "short", 4);
  const auto v = check(head + R"({"t":5,"type":"robot_failed","robots":["r1"]}
)" + stop);
  EXPECT_TRUE(v.empty()) << demir::test::format_violations(v);
}

TEST(Invariants, ReportedAchievedWithTasksOpen) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":1,"type":"mission_end","achieved":true,"reason":"done"}
)"),
             "completion", 3);
}

TEST(Invariants, NotAchievedRunWithOpenTasksIsFine) {
  Fixture f;
  EXPECT_TRUE(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":9,"type":"mission_end","achieved":false,"reason":"time limit"}
)").empty());
}

TEST(Invariants, AchievedTaskRestarted) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":2,"type":"task_started","task":"a","robots":["r4"]}
)"),
             "final", 3);
  // Once: r4 drops the achieved task silently when it learns of it (its end is never logged),
  // so its next task is no second violation (campaign seed 1, run252 and run5966: `exclusive`).
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":2,"type":"task_started","task":"a","robots":["r4"]}
{"t":3,"type":"task_started","task":"c","robots":["r4"]}
)"),
             "final", 3);
}

// Over a lossy radio a second coalition may still be at a task when the first achieves it; it
// stops when a status of the first reaches it. Within the duplicate window that is no loss.
TEST(Invariants, ADuplicateCoalitionStoppingSoonAfterTheAchievementIsFine) {
  Fixture f;
  EXPECT_TRUE(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0.5,"type":"task_started","task":"a","robots":["r4"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":1.5,"type":"task_stopped","task":"a","robots":["r4"],"reason":"duplicate execution: r1"}
)").empty());
}

TEST(Invariants, ADuplicateCoalitionStoppingAfterTheWindowBreaksFinal) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0.5,"type":"task_started","task":"a","robots":["r4"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r1"]}
{"t":2.5,"type":"task_stopped","task":"a","robots":["r4"],"reason":"duplicate execution: r1"}
)"),
             "final", 4);
}

TEST(Invariants, TheAchieversStoppingAfterTheAchievementBreaksFinal) {
  Fixture f;
  expect_one(f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
{"t":0.5,"type":"task_started","task":"a","robots":["r4"]}
{"t":1,"type":"task_achieved","task":"a","robots":["r4"]}
{"t":1.2,"type":"task_stopped","task":"a","robots":["r4"],"reason":"member lost"}
)"),
             "final", 4);
}

TEST(Invariants, MalformedLinesAreReportedNotThrown) {
  Fixture f;
  const auto v = f.check(R"({"t":0,"type":"task_started","task":"a","robots":["r1"]}
this is not json
{"t":2,"type":"task_started","task":"zz","robots":["r2"]}
{"t":1,"type":"auction_opened","task":"c","robots":["nobody"]}
{"type":"bid"}
)");
  ASSERT_EQ(v.size(), 5u) << demir::test::format_violations(v);
  EXPECT_EQ(v[0].line, 2);  // not JSON
  EXPECT_EQ(v[1].line, 3);  // unknown task
  EXPECT_EQ(v[2].line, 4);  // time goes backwards
  EXPECT_EQ(v[3].line, 4);  // unknown robot
  EXPECT_EQ(v[4].line, 5);  // no t
  for (const auto& x : v) EXPECT_EQ(x.invariant, "format");
}

}  // namespace
