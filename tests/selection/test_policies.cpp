// The policy factory and the two baselines (greedy, random) against DPTSS.
#include "fixtures.hpp"

#include <demir/selection/selection_policy.hpp>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <set>

namespace demir::selection {
namespace {

using namespace testing;

Params yaml(const std::string& text) { return Params(YAML::Load(text), "policy.yaml"); }

struct Policies : ::testing::Test {
  // A (cheap, 5 units) and B (critical for self, 10 units, only self and r1 fit it, needs both).
  Mission m;
  TableCosts costs;
  Policies() {
    m.add(task("A", {slot({})}, {}, 5));
    m.add(task("B", {slot({"b"}, 2)}, {}, 10));
    m.add(task("C", {slot({})}, {}, 0));
    m.index();
    costs.costs = {1, 2, 3};
  }
  BeliefSnapshot s() {
    auto b = snapshot(m, {robot("r0", {"b"}), robot("r1", {"b"}), robot("r2", {})}, 0, costs);
    b.curcs = 10;
    return b;
  }
};

TEST_F(Policies, FactoryMakesEachByNameAndRefusesUnknownOnes) {
  for (const auto& n : selection_policy_names()) EXPECT_STREQ(make_selection_policy(n, Params()) ->name(), n.c_str());
  try {
    (void)make_selection_policy("dptts", Params());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'dptss'"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)make_selection_policy("dptss", yaml("critical_treshold: 0.4")), InputError);
  EXPECT_THROW((void)make_selection_policy("dptss", yaml("select_from: bottom")), InputError);
  EXPECT_THROW((void)make_selection_policy("dptss", yaml("schedule_preview: -1")), InputError);
  EXPECT_THROW((void)make_selection_policy("random", yaml("seed: x")), InputError);
  EXPECT_NO_THROW((void)make_selection_policy("dptss", yaml("{critical_threshold: 0.4, select_from: first_fitting, join_when: cheaper, schedule_preview: 0}")));
}

TEST_F(Policies, DptssReservesForTheCriticalTaskGreedyTakesTheCheapest) {
  // DPTSS: L_C = {B} (2/2), R = 10 - 10 = 0; top(S_R) = A (cost 1) needs 5: t_s = φ, idle.
  // Greedy: the cheapest active task that fits curcs: A.
  const auto snap = s();
  const Decision dptss = make_selection_policy("dptss", Params())->decide(snap);
  EXPECT_EQ(dptss.kind, DecisionKind::idle);
  EXPECT_EQ(dptss.critical, (std::vector<int>{1}));
  const Decision greedy = make_selection_policy("greedy", Params())->decide(snap);
  EXPECT_EQ(greedy.kind, DecisionKind::auction);
  EXPECT_EQ(greedy.task, 0);
}

TEST_F(Policies, RandomIsSeededAndPicksAnActiveTaskThatFits) {
  auto snap = s();
  snap.curcs = 100;
  std::set<int> picked;
  for (long seed = 1; seed <= 40; ++seed) {
    auto p = make_selection_policy("random", yaml("seed: " + std::to_string(seed)));
    const Decision d = p->decide(snap);
    ASSERT_EQ(d.kind, DecisionKind::auction);
    picked.insert(d.task);
    EXPECT_EQ(make_selection_policy("random", yaml("seed: " + std::to_string(seed)))->decide(snap), d);
  }
  EXPECT_EQ(picked, (std::set<int>{0, 1, 2}));  // every active task is reachable
  snap.curcs = 0;  // only C (reqcs 0) fits
  EXPECT_EQ(make_selection_policy("random", yaml("seed: 3"))->decide(snap).task, 2);
}

}  // namespace
}  // namespace demir::selection
