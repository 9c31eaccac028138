// Hand-worked examples from the definitions of Sec. IV-B (Algorithms 1-3).
//
// Team:  r0 {a}   r1 {a, b}   r2 {b}
// Mission (deps in brackets):
//   0 A  any robot, reqno 1        suitable: r0 r1 r2  P_ct = 1/3
//   1 B  {b} x 2                   suitable: r1 r2     P_ct = 2/2 = 1
//   2 C  {a}      [A]              suitable: r0 r1     P_ct = 1/2
//   3 D  {c}      [A]              nobody has c: not suitable, not executable, for everyone
//   4 E  {a, b}   [B]              suitable: r1        P_ct = 1/1
//   5 F  any      [C, E]           suitable: all       P_ct = 1/3
// Costs (s):  r0: A 5, C 3, F 2     r1: A 4, B 6, C 2, E 1, F 3     r2: A 7, B 2, F 1
#include "fixtures.hpp"

#include <demir/selection/dptss_selector.hpp>

#include <gtest/gtest.h>

namespace demir::selection {
namespace {

using namespace testing;
using V = std::vector<int>;
enum { A, B, C, D, E, F };

struct PaperExample : ::testing::Test {
  Mission m;
  TableCosts cost[3];
  PaperExample() {
    m.add(task("A", {slot({})}));
    m.add(task("B", {slot({"b"}, 2)}));
    m.add(task("C", {slot({"a"})}, {"A"}));
    m.add(task("D", {slot({"c"})}, {"A"}));
    m.add(task("E", {slot({"a", "b"})}, {"B"}));
    m.add(task("F", {slot({})}, {"C", "E"}));
    m.index();
    cost[0].costs = {5, inf, 3, inf, inf, 2};
    cost[1].costs = {4, 6, 2, inf, 1, 3};
    cost[2].costs = {7, 2, inf, inf, inf, 1};
  }
  BeliefSnapshot for_robot(int self) {
    return snapshot(m, {robot("r0", {"a"}), robot("r1", {"a", "b"}), robot("r2", {"b"})}, self, cost[self]);
  }
  void set_reqcs(std::vector<double> r) {
    for (std::size_t i = 0; i < r.size(); ++i) m.tasks()[i].reqcs = r[i];
    m.index();  // before any selector is built: a selector keeps the mission it first saw
  }
};

TEST_F(PaperExample, Robot0) {
  // r0 fits A, C, F. All but D are executable. Only A has no open predecessor.
  // ECT: A 5, C 5+3 = 8, F max(C 8, E 0: not r0's, duration unknown) + 2 = 10.
  // L_C = {C} (1/2 >= 0.5). Top A fits (curcs = inf) and r1, r2 could also do it: auction.
  const auto s = for_robot(0);
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.eligible_tasks(), (V{A, C, F}));
  EXPECT_EQ(sel.active_tasks(), (V{A}));
  EXPECT_EQ(sel.inactive_tasks(), (V{C, F}));
  EXPECT_EQ(sel.critical_list(), (V{C}));
  EXPECT_EQ(sel.rough_schedule(s), (V{A, C, F}));
  EXPECT_FALSE(sel.suitable(D));
  EXPECT_FALSE(sel.executable(D));
  EXPECT_TRUE(sel.executable(B));  // executable (two b robots exist) but not suitable for r0
  EXPECT_FALSE(sel.eligible(B));
  EXPECT_DOUBLE_EQ(sel.criticality(A), 1.0 / 3);
  const Decision d = sel.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::auction);
  EXPECT_EQ(d.task, A);
  EXPECT_EQ(d.rough_schedule, (V{A}));  // the active head of S_R
  EXPECT_EQ(d.eligible, 3u);
  EXPECT_EQ(d.active, 1u);
  EXPECT_TRUE(d.achievable);
}

TEST_F(PaperExample, Robot1) {
  // r1 fits everything but D. Active: A (4), B (6), ordered by cost.
  // ECT: A 4, B 6, C 4+2 = 6, E 6+1 = 7, F max(6, 7)+3 = 10 -> inactive part C, E, F.
  // L_C by P_ct: B 1, E 1 (tie: lower index first), C 0.5.
  const auto s = for_robot(1);
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.eligible_tasks(), (V{A, B, C, E, F}));
  EXPECT_EQ(sel.active_tasks(), (V{A, B}));
  EXPECT_EQ(sel.inactive_tasks(), (V{C, E, F}));
  EXPECT_EQ(sel.critical_list(), (V{B, E, C}));
  EXPECT_EQ(sel.rough_schedule(s), (V{A, B, C, E, F}));
  const Decision d = sel.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::auction);
  EXPECT_EQ(d.task, A);
  EXPECT_EQ(d.critical, (V{B, E, C}));
}

TEST_F(PaperExample, InactiveTasksFollowEstimatedCompletionTimes) {
  // r0 executes A and expects to finish at t = 100 (now 0). For r1, A is in execution by others
  // (not eligible). ECT: C 100 + 2 = 102, E 6 + 1 = 7, F max(102, 7) + 3 = 105, so E now comes
  // before C although C is earlier in the mission's topological order.
  auto s = for_robot(1);
  s.tasks[A].precinfo.state = TaskState::in_execution;
  s.tasks[A].precinfo.estimated_achievement_time = 100;
  s.tasks[A].coalition = {0};
  s.robots[0].task = A;
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.rough_schedule(s), (V{B, E, C, F}));
  s.now = 99;  // A almost done: C 1 + 2 = 3 < E 7
  EXPECT_EQ(sel.rough_schedule(s), (V{B, C, E, F}));
}

TEST_F(PaperExample, Robot2) {
  // r2 fits A, B, F. Active by cost: B (2), A (7). ECT: F max(C: start 7, E: start 2) + 1 = 8.
  // L_C = {B}; top B is critical: auction to form B's two-robot coalition.
  const auto s = for_robot(2);
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.eligible_tasks(), (V{A, B, F}));
  EXPECT_EQ(sel.active_tasks(), (V{B, A}));
  EXPECT_EQ(sel.critical_list(), (V{B}));
  EXPECT_EQ(sel.rough_schedule(s), (V{B, A, F}));
  const Decision d = sel.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::auction);
  EXPECT_EQ(d.task, B);
}

TEST_F(PaperExample, CriticalThresholdIsAnOption) {
  // At 0.6, C (P_ct 1/2) is no longer critical for r1; B and E (1) still are. At 0.3 A and F
  // (1/3) join L_C, after C.
  const auto s = for_robot(1);
  DptssOptions o;
  o.critical_threshold = 0.6;
  DptssSelector high(o);
  high.rebuild(s);
  EXPECT_EQ(high.critical_list(), (V{B, E}));
  o.critical_threshold = 0.3;
  DptssSelector low(o);
  low.rebuild(s);
  EXPECT_EQ(low.critical_list(), (V{B, E, C, A, F}));
}

TEST_F(PaperExample, UnachievableMissionSelectsNonCriticalActiveTask) {
  // reqcs: A 5, B 10, C 10, E 10. r1's critical tasks B, E, C need 30 > curcs 20: the mission is
  // believed unachievable, the reservation is dropped (R = curcs) and the cheapest active task,
  // A (non-critical), is selected because 20 - 5 >= 0.
  set_reqcs({5, 10, 10, 0, 10, 0});
  auto s = for_robot(1);
  s.curcs = 20;
  DptssSelector sel;
  sel.rebuild(s);
  const Decision d = sel.decide(s);
  EXPECT_FALSE(d.achievable);
  EXPECT_EQ(d.kind, DecisionKind::auction);
  EXPECT_EQ(d.task, A);
  EXPECT_FALSE(sel.critical(A));
}

TEST_F(PaperExample, AchievableMissionReservesCapacityForCriticalTasks) {
  // Same, curcs 30: B, E, C fit exactly, R = 0, and A (non-critical, 5) no longer fits:
  // Algorithm 2 looks at top(S_R) = A only, so t_s = φ; nothing to join: idle.
  // The prose reading (select_from: first_fitting) takes the first active task that passes,
  // B, which is critical.
  set_reqcs({5, 10, 10, 0, 10, 0});
  auto s = for_robot(1);
  s.curcs = 30;
  DptssSelector top;
  top.rebuild(s);
  const Decision d = top.decide(s);
  EXPECT_TRUE(d.achievable);
  EXPECT_EQ(d.kind, DecisionKind::idle);
  EXPECT_EQ(d.task, -1);

  DptssOptions o;
  o.select_from = DptssOptions::SelectFrom::first_fitting;
  DptssSelector first(o);
  first.rebuild(s);
  const Decision f = first.decide(s);
  EXPECT_EQ(f.kind, DecisionKind::auction);
  EXPECT_EQ(f.task, B);
}

TEST_F(PaperExample, IdleWaitingForCriticalTaskThenTakesItWhenActive) {
  // r0, reqcs A 5, C 10, curcs 10: L_C = {C}, R = 0, so A (top, non-critical) does not fit and
  // r0 stays idle, keeping its capacity for C. Once A is achieved (by someone else), C becomes
  // active, tops S_R, is critical and r1 could also do it: auction.
  set_reqcs({5, 0, 10, 0, 0, 0});
  auto s = for_robot(0);
  s.curcs = 10;
  DptssSelector sel;
  sel.rebuild(s);
  Decision d = sel.decide(s);
  EXPECT_TRUE(d.achievable);
  EXPECT_EQ(d.kind, DecisionKind::idle);
  EXPECT_FALSE(sel.active(C));

  s.tasks[A].precinfo.state = TaskState::achieved;
  sel.on_task_achieved(s, A);
  EXPECT_TRUE(sel.active(C));
  d = sel.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::auction);
  EXPECT_EQ(d.task, C);
  EXPECT_EQ(d.rough_schedule, (V{C}));
  EXPECT_EQ(sel.rough_schedule(s), (V{C, F}));
}

TEST_F(PaperExample, BeginsDirectlyWhenNobodyElseIsSuitable) {
  // A and B achieved: r1's active tasks are C (2) and E (1). E tops S_R, needs one robot and
  // r1 is the only robot with {a, b}: no auction needed.
  auto s = for_robot(1);
  s.tasks[A].precinfo.state = TaskState::achieved;
  s.tasks[B].precinfo.state = TaskState::achieved;
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.active_tasks(), (V{E, C}));
  const Decision d = sel.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::begin_directly);
  EXPECT_EQ(d.task, E);
}

TEST_F(PaperExample, ContinuesItsCurrentTask) {
  // r1 executes E: for r1 its own task stays eligible (it is not "in execution by others") and
  // still tops S_R, so r1 continues. r0 sees E in execution by r1 and it is not r0's task.
  auto s = for_robot(1);
  s.tasks[A].precinfo.state = TaskState::achieved;
  s.tasks[B].precinfo.state = TaskState::achieved;
  s.tasks[E].precinfo.state = TaskState::in_execution;
  s.tasks[E].coalition = {1};
  s.robots[1].task = E;
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_TRUE(sel.eligible(E));
  EXPECT_EQ(sel.decide(s).kind, DecisionKind::continue_current);
}

TEST_F(PaperExample, JoinsAnUnderstaffedCoalition) {
  // A and C achieved; B in execution by r2 alone (needs 2). r1 has no active task (E waits for
  // B, F for E), so t_s = φ; B is in T_ie, r1 fits it and the coalition lacks a member: join.
  auto s = for_robot(1);
  s.tasks[A].precinfo.state = TaskState::achieved;
  s.tasks[C].precinfo.state = TaskState::achieved;
  s.tasks[B].precinfo.state = TaskState::in_execution;
  s.tasks[B].coalition = {2};
  s.robots[2].task = B;
  DptssSelector sel;
  sel.rebuild(s);
  EXPECT_EQ(sel.active_tasks(), V{});
  EXPECT_EQ(sel.joinable_tasks(), (V{B}));
  Decision d = sel.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::join);
  EXPECT_EQ(d.task, B);

  // Fully staffed (r0 listed too, as a belief may say): not profitable under `understaffed`,
  // but under `cheaper` r1 joins when its join cost is below the coalition's execution cost.
  s.tasks[B].coalition = {0, 2};
  sel.on_task_changed(s, B);
  EXPECT_EQ(sel.decide(s).kind, DecisionKind::idle);
  s.tasks[B].precinfo.execution_cost = 10;
  DptssOptions o;
  o.join_when = DptssOptions::JoinWhen::cheaper;
  DptssSelector cheaper(o);
  cheaper.rebuild(s);
  d = cheaper.decide(s);
  EXPECT_EQ(d.kind, DecisionKind::join);  // join cost 6 < 10
  s.tasks[B].precinfo.execution_cost = 5;
  EXPECT_EQ(cheaper.decide(s).kind, DecisionKind::idle);  // 6 >= 5
}

TEST_F(PaperExample, FailedRobotMakesTaskUnexecutable) {
  // r2 fails: B needs two b robots, only r1 is left, so B (and E, F behind it) leave r1's T_E.
  auto s = for_robot(1);
  DptssSelector sel;
  sel.rebuild(s);
  s.robots[2].alive = false;
  sel.on_robot_failed(s, 2);
  EXPECT_FALSE(sel.executable(B));
  EXPECT_EQ(sel.eligible_tasks(), (V{A, C, E, F}));
  EXPECT_EQ(sel.active_tasks(), (V{A}));
  // E: only r1 fits, 1/1; A, C, F: r0 and r1 alive fit, 1/2 each (ties by index).
  EXPECT_EQ(sel.critical_list(), (V{E, A, C, F}));
}

}  // namespace
}  // namespace demir::selection
