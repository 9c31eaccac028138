// The rules that keep a big team's negotiation linear rather than quadratic (docs/allocation.md,
// Same-task conflicts): every idle robot that selected a newly eligible task announces it in the
// same round, so only the best announce gets bids, the losers withdraw quietly, and an Award
// re-sent in one round is answered once.
#include "negotiator_fixture.hpp"

#include <gtest/gtest.h>

using namespace demir;
using namespace demir::protocol;

namespace {

using namespace demir::test;

TEST(StormRules, OfSeveralAnnouncesForOneTaskOnlyTheBestGetsABid) {
  Fixture f;
  const auto out = f.deliver({f.msg("r2", Announce{"c", 11, 1, 3.0, {}, 0.0}),
                              f.msg("r4", Announce{"c", 12, 1, 2.0, {}, 0.0}),
                              f.msg("r1", Announce{"c", 13, 1, 2.0, {}, 0.0}),
                              f.msg("r2", Announce{"d", 14, 1, 9.0, {}, 0.0})});
  const auto bids = sent<Bid>(out);
  ASSERT_EQ(bids.size(), 2u) << "one bid per task";
  EXPECT_EQ(bids[0].first, "r1") << "c: the lowest cost, then the lowest id";
  EXPECT_EQ(bids[0].second.auction, 13u);
  EXPECT_EQ(bids[1].first, "r2") << "d had a single announce";
}

TEST(StormRules, AFreshAuctionThatLosesIsWithdrawnToItsBiddersOnly) {
  Fixture f(std::make_shared<Gpr>(), "greedy");
  const auto announced = sent<Announce>(f.first);
  ASSERT_EQ(announced.size(), 1u) << "its policy auctions the cheapest task, a";
  const auto mine = announced[0].second;
  EXPECT_EQ(mine.task, "a");
  f.deliver({f.msg("r4", Bid{"a", mine.auction, "r3", 6.0, false})});
  // r1 announces a at a lower cost: r3's auction has lost the same-task conflict.
  const auto out = f.deliver({f.msg("r1", Announce{"a", 21, 2, 1.0, {}, 0.0})});
  const auto cancels = sent<Cancel>(out);
  ASSERT_EQ(cancels.size(), 1u);
  EXPECT_EQ(cancels[0].first, "r4") << "told to its bidder, not broadcast";
  EXPECT_EQ(cancels[0].second.auction, mine.auction);
  const auto bids = sent<Bid>(out);
  ASSERT_EQ(bids.size(), 1u);
  EXPECT_EQ(bids[0].first, "r1") << "and it bids in the winner's auction";
  // A robot that missed r1's announce bids in the withdrawn auction: it is told at once.
  const auto late = sent<Cancel>(f.deliver({f.msg("r2", Bid{"a", mine.auction, "r3", 6.0, false})}));
  ASSERT_EQ(late.size(), 1u);
  EXPECT_EQ(late[0].first, "r2");
}

TEST(StormRules, AnAwardResentInTheSameRoundIsAnsweredOnce) {
  Fixture f;
  const auto r = replies(f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2}),
                                    f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2})}));
  ASSERT_EQ(r.size(), 1u) << "not an accept and then a decline 'lost the tie-break' to itself";
  EXPECT_TRUE(r[0].accept);
  EXPECT_EQ(f.agent->current_task(), "a");
}

TEST(StormRules, ARobotLeftOutOfALaterAwardOfItsAuctionDropsTheCommitment) {
  Fixture f;
  f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2})});
  ASSERT_EQ(f.agent->current_task(), "a");
  f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r4"}, 5.0, 2})});
  EXPECT_EQ(f.agent->current_task(), "") << "replaced: holding on would make a phantom coalition";
}

TEST(StormRules, AReplacedMemberCanMakeThisRobotTheLeaderWhoThenStarts) {
  Fixture f;
  // r1 auctions without being a member: the lowest member id leads, r2.
  f.deliver({f.msg("r1", Award{"a", 7, {"r2", "r3"}, 5.0, 2})});
  agent::Outbox out;
  f.agent->step(0.0, 0.1, RobotState{}, out);  // in place: Ready to r2
  const auto ready = sent<Ready>(out);
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].first, "r2");
  // r2 declined; r4 replaces it: r3 is now the lowest id, so the leader, and counts itself ready.
  f.deliver({f.msg("r1", Award{"a", 7, {"r3", "r4"}, 5.0, 2})});
  const auto starts = sent<Start>(f.deliver({f.msg("r4", Ready{"a", "r3"})}));
  ASSERT_EQ(starts.size(), 1u) << "the new leader starts once the other member is in place";
  EXPECT_EQ(starts[0].second.members, (std::vector<std::string>{"r3", "r4"}));
}

}  // namespace
