// Contract every tie-break rule must meet: every robot must resolve a conflict the same way,
// so `wins` has to be a deterministic strict weak ordering over auction claims.
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/sdk/contract/params_contract.hpp>
#include <demir/sdk/contract/plugin_under_test.hpp>

#include <random>

namespace {

using demir::AuctionClaim;
using demir::contract::PluginUnderTest;

class TieBreakContract : public ::testing::Test {
 protected:
  void SetUp() override {
    loader_ = PluginUnderTest::get().loader();
    rule_ = loader_->create<demir::TieBreakRule>(PluginUnderTest::get().id, {});
    ASSERT_TRUE(rule_);
  }
  // Claims drawn so that equal reqno, equal cost and equal auctioneer all happen often.
  std::vector<AuctionClaim> claims(std::uint64_t seed, int n) const {
    std::mt19937_64 rng(seed);
    std::vector<AuctionClaim> out;
    for (int i = 0; i < n; ++i) {
      out.push_back({"t" + std::to_string(rng() % 6), static_cast<int>(1 + rng() % 3),
                     static_cast<double>(rng() % 4) * 0.5, "r" + std::to_string(rng() % 4)});
    }
    return out;
  }
  std::unique_ptr<demir::PluginLoader> loader_;
  std::shared_ptr<demir::TieBreakRule> rule_;
};

TEST_F(TieBreakContract, Irreflexive) {
  for (const auto& a : claims(1, 200)) EXPECT_FALSE(rule_->wins(a, a)) << a.task << " beats itself";
}

TEST_F(TieBreakContract, Antisymmetric) {
  const auto cs = claims(2, 120);
  for (const auto& a : cs)
    for (const auto& b : cs) EXPECT_FALSE(rule_->wins(a, b) && rule_->wins(b, a));
}

TEST_F(TieBreakContract, TransitiveAndIncomparabilityTransitive) {
  const auto cs = claims(3, 40);
  auto equiv = [&](const AuctionClaim& a, const AuctionClaim& b) { return !rule_->wins(a, b) && !rule_->wins(b, a); };
  for (const auto& a : cs)
    for (const auto& b : cs)
      for (const auto& c : cs) {
        if (rule_->wins(a, b) && rule_->wins(b, c)) {
          EXPECT_TRUE(rule_->wins(a, c));
        }
        if (equiv(a, b) && equiv(b, c)) {
          EXPECT_TRUE(equiv(a, c));
        }
      }
}

TEST_F(TieBreakContract, DeterministicAcrossInstances) {
  auto other = loader_->create<demir::TieBreakRule>(PluginUnderTest::get().id, {});
  const auto cs = claims(4, 60);
  for (const auto& a : cs)
    for (const auto& b : cs) EXPECT_EQ(rule_->wins(a, b), other->wins(a, b));
}

TEST_F(TieBreakContract, DistinctAuctionsAreAlwaysOrdered) {
  // Two auctions with different auctioneers or tasks must not be left tied: a tie would let two
  // robots each believe their own auction won.
  const auto cs = claims(5, 80);
  for (const auto& a : cs)
    for (const auto& b : cs)
      if (a.task != b.task || a.auctioneer != b.auctioneer) {
        EXPECT_TRUE(rule_->wins(a, b) || rule_->wins(b, a));
      }
}

DEMIR_PARAMS_CONTRACT_TESTS(TieBreakParams, demir::plugin::Kind::tie_break_rule)

}  // namespace

DEMIR_CONTRACT_MAIN("demir_tie_break_contract")
