// Multi-slot tasks: suitable if self fits one slot, executable if robots can be matched to all
// slots (one robot per slot place), P_ct the worst slot self fits. Also run-time reqno.
#include "fixtures.hpp"

#include <demir/selection/dptss_selector.hpp>

#include <gtest/gtest.h>

namespace demir::selection {
namespace {

using namespace testing;

struct TwoSlots : ::testing::Test {
  Mission m;
  TableCosts costs;
  TwoSlots() {
    // One robot with {a} and one with {a, b}, at the same time.
    m.add(task("T", {slot({"a"}), slot({"a", "b"})}));
    m.index();
    costs.costs = {1};
  }
};

TEST_F(TwoSlots, CountingPerSlotIsNotEnoughAMatchingIsNeeded) {
  // r0 {a, b}, r1 {b}: each slot has a fitting robot (r0 both times) but r1 fits neither, so no
  // assignment of two distinct robots exists.
  const auto s = snapshot(m, {robot("r0", {"a", "b"}), robot("r1", {"b"})}, 0, costs);
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_TRUE(sel.suitable(0));
  EXPECT_FALSE(sel.executable(0));
  EXPECT_FALSE(sel.eligible(0));
  EXPECT_EQ(sel.decide(s).kind, DecisionKind::idle);
}

TEST_F(TwoSlots, MatchingExistsAndCriticalityIsTheTightestSlotSelfFits) {
  // r0 {a, b}, r1 {a}: r1 -> {a}, r0 -> {a, b}. For r0: slot {a} 1/2, slot {a, b} 1/1 -> 1.
  // For r1: only slot {a}, 1/2.
  const auto team = std::vector<RobotBelief>{robot("r0", {"a", "b"}), robot("r1", {"a"})};
  DptssSelector sel0, sel1;
  sel0.rebuild(snapshot(m, team, 0, costs));
  sel1.rebuild(snapshot(m, team, 1, costs));
  EXPECT_TRUE(sel0.executable(0));
  EXPECT_DOUBLE_EQ(sel0.criticality(0), 1.0);
  EXPECT_DOUBLE_EQ(sel1.criticality(0), 0.5);
  EXPECT_EQ(sel0.other_suitable_robots(0), 1);
}

TEST_F(TwoSlots, ReqnoChangeGoesToTheMostGeneralSlot) {
  // reqno 2 -> 3: the most general slot ({a}) now needs two robots; r0, r1, r2 all have a, r0 the b.
  auto s = snapshot(m, {robot("r0", {"a", "b"}), robot("r1", {"a"}), robot("r2", {"a"})}, 1, costs);
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_DOUBLE_EQ(sel.criticality(0), 1.0 / 3);
  s.tasks[0].reqno = 3;
  sel.on_reqno_changed(s, 0);
  EXPECT_TRUE(sel.executable(0));
  EXPECT_DOUBLE_EQ(sel.criticality(0), 2.0 / 3);
  s.tasks[0].reqno = 4;  // {a} x 3 and {a, b} x 1 need four robots: only three exist
  sel.on_reqno_changed(s, 0);
  EXPECT_FALSE(sel.executable(0));
  s.tasks[0].reqno = 1;  // a decrease drains the most general slot: only {a, b} x 1 is left, r1 cannot
  sel.on_reqno_changed(s, 0);
  EXPECT_FALSE(sel.suitable(0));
}

TEST(Snapshot, InconsistentSnapshotsAreInputErrors) {
  Mission m;
  m.add(task("T", {slot({"a"})}));
  m.index();
  TableCosts costs;
  costs.costs = {1};
  auto s = snapshot(m, {robot("r0", {"a"})}, 0, costs);
  DptssSelector sel;
  s.tasks[0].coalition = {7};
  EXPECT_THROW(sel.rebuild(s), InputError);
  s.tasks[0].coalition = {};
  s.tasks[0].reqno = -1;
  EXPECT_THROW(sel.rebuild(s), InputError);
  s.tasks[0].reqno = 1;
  s.self = 3;
  EXPECT_THROW(sel.rebuild(s), InputError);
  s.self = 0;
  s.tasks.clear();
  EXPECT_THROW(sel.rebuild(s), InputError);
  s.tasks.resize(1);
  costs.costs = {std::numeric_limits<double>::quiet_NaN()};
  EXPECT_THROW(sel.rebuild(s), InputError);
  costs.costs = {1};
  sel.rebuild(s);
  EXPECT_THROW(sel.on_task_changed(s, 5), InputError);
  s.robots[0].task = 0;  // self's commitment changed behind the selector's back
  EXPECT_THROW((void)sel.decide(s), InputError);
  EXPECT_THROW((void)DptssSelector().decide(s), InputError);
}

TEST(Snapshot, InitialTakesReqnoFromTheMissionAndCapacityFromTheTeam) {
  Mission m;
  m.add(task("T", {slot({"a"}, 2), slot({"b"}, 1)}));
  m.index();
  Team team;
  RobotSpec r0, r1;
  r0.id = "r0";
  r0.capabilities = {"a"};
  r0.capacity = 12;
  r1.id = "r1";
  r1.capabilities = {"a", "b"};
  team.robots = {r0, r1};
  TableCosts costs;
  costs.costs = {1};
  const auto s = BeliefSnapshot::initial(m, team, 0, costs);
  EXPECT_NO_THROW(s.validate());
  EXPECT_EQ(s.tasks.at(0).reqno, 3);
  EXPECT_EQ(s.tasks.at(0).state(), TaskState::open);
  EXPECT_DOUBLE_EQ(s.curcs, 12);
  EXPECT_EQ(s.robots.at(1).capabilities, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.current_task(), -1);
  EXPECT_GT(memory_bytes(s), sizeof(BeliefSnapshot));
}

TEST(Snapshot, AThrowingRebuildLeavesNoHalfBuiltSelector) {
  Mission m;
  m.add(task("T", {slot({})}));
  m.index();
  TableCosts costs;
  costs.costs = {1};
  auto s = snapshot(m, {robot("r0", {})}, 0, costs);
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.decide(s).task, 0);
  costs.costs = {-1};  // a broken cost function
  EXPECT_THROW(sel.rebuild(s), InputError);
  EXPECT_THROW((void)sel.decide(s), InputError);
  EXPECT_THROW(sel.on_task_changed(s, 0), InputError);
  costs.costs = {1};
  sel.rebuild(s);
  EXPECT_EQ(sel.decide(s).task, 0);
}

}  // namespace
}  // namespace demir::selection
