// Properties on random missions and teams, each checked against an independent brute force:
// S_R is a topological order of T_E; a selected task satisfies C1 and C2; identical snapshots
// give identical decisions; repairing after each event equals rebuilding from scratch.
#include "fixtures.hpp"

#include <demir/selection/dptss_selector.hpp>
#include <demir/selection/selection_policy.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace demir::selection {
namespace {

using namespace testing;

struct World {
  Mission m;
  std::vector<RobotBelief> robots;
  TableCosts costs;
  BeliefSnapshot s;
};

const std::vector<std::string> kCaps{"a", "b", "c", "d"};

std::vector<std::string> some_caps(std::mt19937& rng, int most) {
  std::vector<std::string> c;
  for (const auto& k : kCaps)
    if (static_cast<int>(c.size()) < most && rng() % 3 == 0) c.push_back(k);
  return c;  // kCaps is sorted, so c is
}

std::unique_ptr<World> make_world(unsigned seed, int n, int robots) {
  std::mt19937 rng(seed);
  auto w = std::make_unique<World>();
  for (int i = 0; i < n; ++i) {
    std::vector<std::string> deps;
    for (int j = std::max(0, i - 8); j < i; ++j)
      if (rng() % 4 == 0) deps.push_back("t" + std::to_string(j));
    std::vector<Slot> slots{slot(some_caps(rng, 2), 1 + static_cast<int>(rng() % 2))};
    if (rng() % 4 == 0) slots.push_back(slot(some_caps(rng, 2), 1));
    w->m.add(task("t" + std::to_string(i), slots, deps, static_cast<double>(rng() % 6)));
    w->costs.costs.push_back(rng() % 20 == 0 ? inf : static_cast<double>(rng() % 8));  // ties happen
    w->costs.joins.push_back(static_cast<double>(rng() % 8));
  }
  w->m.index();
  for (int r = 0; r < robots; ++r) w->robots.push_back(robot("r" + std::to_string(r), some_caps(rng, 4)));
  w->s = snapshot(w->m, w->robots, static_cast<int>(rng() % static_cast<unsigned>(robots)), w->costs);
  // Consistent states: a task is achieved or in execution only after its predecessors.
  for (const int i : w->m.topological_order()) {
    bool ready = true;
    for (const int p : w->m.predecessors()[static_cast<std::size_t>(i)])
      ready &= w->s.tasks[static_cast<std::size_t>(p)].state() == TaskState::achieved;
    if (!ready) continue;
    const unsigned roll = rng() % 10;
    auto& b = w->s.tasks[static_cast<std::size_t>(i)];
    if (roll < 3) b.precinfo.state = TaskState::achieved;
    else if (roll < 5) {
      b.precinfo.state = TaskState::in_execution;
      b.precinfo.execution_cost = static_cast<double>(rng() % 10);
      b.precinfo.estimated_achievement_time = static_cast<double>(rng() % 10);
      for (int r = 0; r < robots; ++r)
        if (rng() % 3 == 0 && w->s.robots[static_cast<std::size_t>(r)].task < 0) {
          b.coalition.push_back(r);
          w->s.robots[static_cast<std::size_t>(r)].task = i;
        }
    }
  }
  for (auto& r : w->s.robots) r.alive = rng() % 8 != 0;
  w->s.curcs = rng() % 3 == 0 ? inf : static_cast<double>(rng() % 25);
  return w;
}

bool has_all(const std::vector<std::string>& have, const std::vector<std::string>& need) {
  return std::includes(have.begin(), have.end(), need.begin(), need.end());
}

// C1 by brute force: distinct alive robots (self always) can fill every place of every slot.
bool staffable(const BeliefSnapshot& s, int t) {
  const Task& task = s.mission->tasks()[static_cast<std::size_t>(t)];
  std::vector<int> counts;
  for (const auto& sl : task.slots) counts.push_back(sl.count);
  int delta = s.tasks[static_cast<std::size_t>(t)].reqno - task.reqno();  // docs/dptss.md rule
  if (delta > 0 && !counts.empty()) counts[0] += delta;
  for (auto& c : counts) {
    const int take = std::min(c, std::max(0, -delta));
    c -= take;
    delta += take;
  }
  std::vector<const std::vector<std::string>*> places;
  for (std::size_t k = 0; k < counts.size(); ++k)
    for (int c = 0; c < counts[k]; ++c) places.push_back(&task.slots[k].capabilities);
  std::vector<char> used(s.robots.size(), 0);
  const auto fill = [&](auto&& self, std::size_t p) -> bool {
    if (p == places.size()) return true;
    for (std::size_t r = 0; r < s.robots.size(); ++r) {
      if (used[r] || !(s.robots[r].alive || static_cast<int>(r) == s.self) || !has_all(s.robots[r].capabilities, *places[p]))
        continue;
      used[r] = 1;
      if (self(self, p + 1)) return true;
      used[r] = 0;
    }
    return false;
  };
  return fill(fill, 0);
}

bool self_fits(const BeliefSnapshot& s, int t) {
  for (const auto& sl : s.mission->tasks()[static_cast<std::size_t>(t)].slots)
    if (sl.count > 0 && has_all(s.robots[static_cast<std::size_t>(s.self)].capabilities, sl.capabilities)) return true;
  return false;
}

bool preds_achieved(const BeliefSnapshot& s, int t) {
  for (const int p : s.mission->predecessors()[static_cast<std::size_t>(t)])
    if (s.tasks[static_cast<std::size_t>(p)].state() != TaskState::achieved) return false;
  return true;
}

void check_selected_task(const BeliefSnapshot& s, const Decision& d) {
  if (d.kind == DecisionKind::idle) {
    EXPECT_EQ(d.task, -1);
    return;
  }
  ASSERT_GE(d.task, 0);
  const auto& b = s.tasks[static_cast<std::size_t>(d.task)];
  EXPECT_TRUE(self_fits(s, d.task));
  EXPECT_TRUE(preds_achieved(s, d.task));  // C2
  EXPECT_NE(b.state(), TaskState::achieved);
  if (d.kind == DecisionKind::join) {
    EXPECT_EQ(b.state(), TaskState::in_execution);
    EXPECT_NE(d.task, s.current_task());
  } else {
    EXPECT_TRUE(staffable(s, d.task));  // C1
    if (d.task != s.current_task()) {
      EXPECT_NE(b.state(), TaskState::in_execution);
    }
    EXPECT_EQ(d.kind == DecisionKind::continue_current, d.task == s.current_task());
  }
}

void check_topological(const BeliefSnapshot& s, const DptssSelector& sel) {
  const std::vector<int> sr = sel.rough_schedule(s);
  std::vector<int> sorted = sr;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, sel.eligible_tasks());
  const std::size_t n = s.tasks.size();
  std::vector<int> pos(n, -1);
  for (std::size_t k = 0; k < sr.size(); ++k) pos[static_cast<std::size_t>(sr[k])] = static_cast<int>(k);
  // Precedence is transitive: an eligible ancestor must come first even through ineligible tasks.
  std::vector<std::vector<char>> anc(n, std::vector<char>(n, 0));
  for (const int v : s.mission->topological_order())
    for (const int p : s.mission->predecessors()[static_cast<std::size_t>(v)]) {
      anc[static_cast<std::size_t>(v)][static_cast<std::size_t>(p)] = 1;
      for (std::size_t a = 0; a < n; ++a) anc[static_cast<std::size_t>(v)][a] |= anc[static_cast<std::size_t>(p)][a];
    }
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t u = 0; u < n; ++u)
      if (anc[v][u] && pos[u] >= 0 && pos[v] >= 0) {
        EXPECT_LT(pos[u], pos[v]) << u << " must precede " << v;
      }
}

void check_sets(const BeliefSnapshot& s, const DptssSelector& sel) {
  for (int t = 0; t < static_cast<int>(s.tasks.size()); ++t) {
    const auto& b = s.tasks[static_cast<std::size_t>(t)];
    const bool open = b.state() == TaskState::open || (b.state() == TaskState::in_execution && t == s.current_task());
    EXPECT_EQ(sel.suitable(t), self_fits(s, t)) << t;
    EXPECT_EQ(sel.executable(t), staffable(s, t)) << t;
    EXPECT_EQ(sel.eligible(t), open && self_fits(s, t) && staffable(s, t)) << t;
    EXPECT_EQ(sel.active(t), sel.eligible(t) && preds_achieved(s, t)) << t;
  }
}

TEST(Properties, RandomMissions) {
  for (unsigned seed = 1; seed <= 150; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto w = make_world(seed, 5 + static_cast<int>(seed % 40), 2 + static_cast<int>(seed % 5));
    DptssSelector sel;
    sel.rebuild(w->s);
    check_sets(w->s, sel);
    check_topological(w->s, sel);
    for (const auto& name : selection_policy_names()) {
      const Decision d = make_selection_policy(name, Params())->decide(w->s);
      check_selected_task(w->s, d);
      BeliefSnapshot copy = w->s;
      EXPECT_EQ(make_selection_policy(name, Params())->decide(copy), d) << name;
    }
    if (HasFailure()) return;
  }
}

void expect_same(const DptssSelector& repaired, const BeliefSnapshot& s) {
  DptssSelector fresh;
  fresh.rebuild(s);
  EXPECT_EQ(repaired.eligible_tasks(), fresh.eligible_tasks());
  EXPECT_EQ(repaired.active_tasks(), fresh.active_tasks());
  EXPECT_EQ(repaired.critical_list(), fresh.critical_list());
  EXPECT_EQ(repaired.joinable_tasks(), fresh.joinable_tasks());
  EXPECT_EQ(repaired.rough_schedule(s), fresh.rough_schedule(s));
  EXPECT_EQ(repaired.decide(s), fresh.decide(s));
}

TEST(Properties, RepairEqualsRebuild) {
  for (unsigned seed = 1; seed <= 100; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto w = make_world(seed, 10 + static_cast<int>(seed % 50), 3 + static_cast<int>(seed % 4));
    BeliefSnapshot& s = w->s;
    std::mt19937 rng(seed * 7919);
    DptssSelector sel;
    sel.rebuild(s);
    const int n = static_cast<int>(s.tasks.size());
    for (int step = 0; step < 40; ++step) {
      const int t = static_cast<int>(rng() % static_cast<unsigned>(n));
      auto& b = s.tasks[static_cast<std::size_t>(t)];
      const unsigned event = rng() % 7;
      SCOPED_TRACE("step " + std::to_string(step) + " event " + std::to_string(event) + " task " + std::to_string(t));
      switch (event) {
        case 0:  // achieved (the usual event); achieved is final
        case 1:
          if (b.state() == TaskState::achieved || !preds_achieved(s, t)) continue;
          b.precinfo.state = TaskState::achieved;
          for (auto& r : s.robots)
            if (r.task == t) r.task = -1;
          b.coalition.clear();
          sel.on_task_achieved(s, t);
          break;
        case 2: {  // someone starts it, or self commits to it
          if (b.state() != TaskState::open) continue;
          const int r = static_cast<int>(rng() % s.robots.size());
          const int old = s.robots[static_cast<std::size_t>(r)].task;
          if (old >= 0) continue;
          b.precinfo.state = TaskState::in_execution;
          b.coalition.push_back(r);
          s.robots[static_cast<std::size_t>(r)].task = t;
          sel.on_task_changed(s, t);
          break;
        }
        case 3:
          b.reqno = static_cast<int>(rng() % 4);
          sel.on_reqno_changed(s, t);
          break;
        case 4: {
          const int r = static_cast<int>(rng() % s.robots.size());
          if (r == s.self || !s.robots[static_cast<std::size_t>(r)].alive) continue;
          s.robots[static_cast<std::size_t>(r)].alive = false;
          sel.on_robot_failed(s, r);
          break;
        }
        case 5:
          s.robots.push_back(robot("new" + std::to_string(step), some_caps(rng, 3)));
          sel.on_robot_added(s, static_cast<int>(s.robots.size()) - 1);
          break;
        case 6:  // self moved: its costs change (ties stay likely)
          for (auto& c : w->costs.costs)
            if (std::isfinite(c)) c = static_cast<double>(rng() % 8);
          sel.on_costs_changed(s);
          break;
      }
      expect_same(sel, s);
      if (HasFailure()) return;
    }
  }
}

// A predecessor and its successor achieved between two decisions (one message round can bring
// both): the successor's own successors must become active. The repair once refreshed the
// successor while counting its predecessor, saw it "already achieved" when its own turn came,
// and never told its successors (PSPLIB j301_7 stalled forever on this).
TEST(Properties, PolicyRepairSeesAChainAchievedAtOnce) {
  Mission m;
  m.add(task("a", {slot({"x"})}));
  m.add(task("b", {slot({"x"})}, {"a"}));
  m.add(task("c", {slot({"x"})}, {"b"}));
  m.index();
  TableCosts costs;
  costs.costs = {1, 1, 1};
  costs.joins = {1, 1, 1};
  BeliefSnapshot s = snapshot(m, {robot("r0", {"x"}), robot("r1", {"x"})}, 0, costs);
  auto policy = make_selection_policy("dptss", Params());
  EXPECT_EQ(policy->decide(s).task, 0);
  s.tasks[0].precinfo.state = TaskState::achieved;
  s.tasks[1].precinfo.state = TaskState::achieved;
  const Decision d = policy->decide(s);
  DptssSelector fresh;
  fresh.rebuild(s);
  EXPECT_EQ(d, fresh.decide(s));
  EXPECT_EQ(d.task, 2) << "c's predecessors are all achieved: it is active";
  EXPECT_EQ(d.active, 1u);
}

// The policies repair their selector from what changed in the snapshot since their last call
// (docs/dptss.md, "The agent's call pattern"; the baselines share the repair). Here nobody tells
// them what changed: each step edits the snapshot in place, sometimes several things at once (as
// a message round does), and the decision must equal a fresh policy's, which rebuilds. Half the
// seeds keep a team version (BeliefSnapshot::team_version), bumped when the team changes.
void repair_equals_rebuild(const std::string& name) {
  for (unsigned seed = 1; seed <= 60; ++seed) {
    SCOPED_TRACE(name + ", seed " + std::to_string(seed));
    const auto w = make_world(seed, 10 + static_cast<int>(seed % 50), 3 + static_cast<int>(seed % 4));
    BeliefSnapshot& s = w->s;
    const bool versioned = seed % 2 == 0;  // team_version and alive_version kept, or both 0
    s.team_version = versioned ? 1 : 0;
    s.alive_version = versioned ? 1 : 0;
    std::mt19937 rng(seed * 104729);
    auto policy = make_selection_policy(name, Params());
    const int n = static_cast<int>(s.tasks.size());
    for (int step = 0; step < 40; ++step) {
      const int events = 1 + static_cast<int>(rng() % 3);
      for (int k = 0; k < events; ++k) {
        const int t = static_cast<int>(rng() % static_cast<unsigned>(n));
        auto& b = s.tasks[static_cast<std::size_t>(t)];
        const int r = static_cast<int>(rng() % s.robots.size());
        auto& rb = s.robots[static_cast<std::size_t>(r)];
        switch (rng() % 10) {
          case 0:
          case 1:  // achieved
            if (b.state() == TaskState::achieved || !preds_achieved(s, t)) break;
            b.precinfo.state = TaskState::achieved;
            for (auto& x : s.robots)
              if (x.task == t) x.task = -1;
            b.coalition.clear();
            break;
          case 2:  // r starts it (r may be self: its own commitment changes)
            if (b.state() != TaskState::open || rb.task >= 0) break;
            b.precinfo.state = TaskState::in_execution;
            b.coalition.push_back(r);
            rb.task = t;
            break;
          case 3:  // back to open (a cancel, a stop)
            if (b.state() != TaskState::in_execution) break;
            for (auto& x : s.robots)
              if (x.task == t) x.task = -1;
            b.precinfo = PrecInfo{};
            b.coalition.clear();
            break;
          case 4:
            b.reqno = static_cast<int>(rng() % 4);
            break;
          case 5:  // failure or revival
            if (r != s.self) rb.alive = !rb.alive, s.alive_version += versioned;
            break;
          case 6:
            s.robots.push_back(robot("new" + std::to_string(step), some_caps(rng, 3)));
            s.team_version += versioned;
            break;
          case 7:  // self moved
            for (auto& c : w->costs.costs)
              if (std::isfinite(c)) c = static_cast<double>(rng() % 8);
            break;
          case 8:
            s.curcs = static_cast<double>(rng() % 10);
            break;
          case 9:  // a robot's capabilities change, the team's size does not
            rb.capabilities = some_caps(rng, 3);
            s.team_version += versioned;
            break;
        }
      }
      SCOPED_TRACE("step " + std::to_string(step));
      auto fresh = make_selection_policy(name, Params());
      EXPECT_EQ(policy->decide(s), fresh->decide(s));
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(Properties, PolicyRepairEqualsRebuild) { repair_equals_rebuild("dptss"); }
TEST(Properties, GreedyRepairEqualsRebuild) { repair_equals_rebuild("greedy"); }
TEST(Properties, RandomRepairEqualsRebuild) { repair_equals_rebuild("random"); }

}  // namespace
}  // namespace demir::selection
