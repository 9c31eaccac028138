// The GPR rule's own ordering (the generic contract is in sdk/contract/tie_break):
// more robots needed wins; equal → lower cost; equal → lower auctioneer id.
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace {

std::shared_ptr<demir::TieBreakRule> gpr(const std::string& yaml = "{}") {
  static demir::PluginLoader loader({SHIPPED_PLUGIN_DIR});
  return loader.create<demir::TieBreakRule>("gpr", demir::Params(YAML::Load(yaml), "gpr.yaml"));
}

}  // namespace

TEST(Gpr, GreaterResourceRequirementWinsWhateverTheCost) {
  auto rule = gpr();
  EXPECT_TRUE(rule->wins({"heavy", 3, 100.0, "r9"}, {"light", 1, 1.0, "r0"}));
  EXPECT_FALSE(rule->wins({"light", 1, 1.0, "r0"}, {"heavy", 3, 100.0, "r9"}));
}

TEST(Gpr, EqualReqnoLowerCostWins) {
  auto rule = gpr();
  EXPECT_TRUE(rule->wins({"a", 2, 4.0, "r5"}, {"b", 2, 5.0, "r1"}));
  EXPECT_FALSE(rule->wins({"b", 2, 5.0, "r1"}, {"a", 2, 4.0, "r5"}));
}

TEST(Gpr, EqualCostLowerRobotIdWins) {
  auto rule = gpr();
  EXPECT_TRUE(rule->wins({"a", 2, 4.0, "r1"}, {"b", 2, 4.0, "r2"}));
  EXPECT_FALSE(rule->wins({"b", 2, 4.0, "r2"}, {"a", 2, 4.0, "r1"}));
}

TEST(Gpr, CostsWithinEpsilonAreEqual) {
  auto rule = gpr("{cost_epsilon: 0.5}");
  // 4.1 and 4.2 fall in the same 0.5 s bucket: the robot id decides.
  EXPECT_TRUE(rule->wins({"a", 2, 4.2, "r1"}, {"b", 2, 4.1, "r2"}));
}

TEST(Gpr, SortingRandomClaimsGivesTheDocumentedOrder) {
  auto rule = gpr();
  std::mt19937_64 rng(7);
  std::vector<demir::AuctionClaim> cs;
  for (int i = 0; i < 500; ++i)
    cs.push_back({"t" + std::to_string(i), static_cast<int>(1 + rng() % 4), static_cast<double>(rng() % 10),
                  "r" + std::to_string(rng() % 10)});
  std::sort(cs.begin(), cs.end(), [&](const auto& a, const auto& b) { return rule->wins(a, b); });
  for (std::size_t i = 1; i < cs.size(); ++i) {
    const auto& a = cs[i - 1];
    const auto& b = cs[i];
    ASSERT_GE(a.reqno, b.reqno);
    if (a.reqno == b.reqno) {
      ASSERT_LE(a.cost, b.cost);
      if (a.cost == b.cost) {
        ASSERT_LE(a.auctioneer, b.auctioneer);
      }
    }
  }
}

TEST(Gpr, RefusesUnknownParameters) {
  try {
    (void)gpr("{cost_epsilom: 1}");
    FAIL() << "expected an InputError";
  } catch (const demir::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "gpr.yaml:1:2: unknown key 'cost_epsilom'; did you mean 'cost_epsilon'?");
  }
}
