// The answers that close the windows the SPIN model found (docs/protocol.md, Findings): a
// declined auction stays declined, and an announce of a task this robot executes or knows
// achieved is answered before the announcer's deadline.
#include "negotiator_fixture.hpp"

#include <gtest/gtest.h>

using namespace demir;
using namespace demir::protocol;

namespace {

using namespace demir::test;

// Finding 1: r3 declines r1's award of a (the tie-break prefers b); b is then cancelled, and a
// retransmission of r1's award of a, sent before the decline reached r1, arrives. r1 has
// replaced r3 already, so r3 must decline it again rather than take a.
TEST(AnnounceAnswers, AnAwardOnceDeclinedIsDeclinedAgain) {
  Fixture f;
  const auto first = replies(f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2}),
                                        f.msg("r2", Award{"b", 1, {"r2", "r3", "r4"}, 7.0, 3})}));
  ASSERT_EQ(first.size(), 2u);
  ASSERT_EQ(f.agent->current_task(), "b");
  f.deliver({f.msg("r2", Cancel{"b", 1, "could not fill slots"})});
  ASSERT_EQ(f.agent->current_task(), "");
  const auto again = replies(f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2})}));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_FALSE(again[0].accept);
  EXPECT_EQ(again[0].reason, "declined before");
  EXPECT_EQ(f.agent->current_task(), "");
  // Another auction of a by r1 is a new one: it may be accepted.
  const auto fresh = replies(f.deliver({f.msg("r1", Award{"a", 2, {"r1", "r3"}, 5.0, 2})}));
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_TRUE(fresh[0].accept);
  EXPECT_EQ(f.agent->current_task(), "a");
}

// Finding 2: a robot that knows the task achieved tells an announcer that missed it.
TEST(AnnounceAnswers, AnAnnounceOfAnAchievedTaskIsAnsweredWithAchieved) {
  Fixture f;
  f.deliver({f.msg("r1", Achieved{"c", {"r1"}})});
  const auto out = f.deliver({f.msg("r2", Announce{"c", 4, 1, 7.0, {}, 0.0})});
  const auto achieved = sent<Achieved>(out);
  ASSERT_EQ(achieved.size(), 1u);
  EXPECT_EQ(achieved[0].first, "r2");
  EXPECT_EQ(achieved[0].second.task, "c");
  EXPECT_TRUE(sent<Bid>(out).empty());
}

// Finding 2: the robot executing a task answers an announce of it with its Status, which says
// it executes it (so the announcer withdraws, on_status); one not yet started stays silent.
TEST(AnnounceAnswers, AnAnnounceOfATaskBeingExecutedIsAnsweredWithTheStatus) {
  Fixture f;
  ASSERT_TRUE(replies(f.deliver({f.msg("r1", Award{"c", 1, {"r3"}, 7.0, 1})})).at(0).accept);
  ASSERT_FALSE(f.agent->executing());
  EXPECT_TRUE(sent<Status>(f.deliver({f.msg("r2", Announce{"c", 4, 1, 7.0, {}, 0.0})})).empty());
  agent::Outbox stepped;
  f.agent->step(0.1, 0.1, RobotState{}, stepped);
  ASSERT_TRUE(f.agent->executing());
  const auto statuses = sent<Status>(f.deliver({f.msg("r4", Announce{"c", 6, 1, 7.0, {}, 0.0})}, 0.2));
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].first, "r4");
  EXPECT_EQ(statuses[0].second.task, "c");
  EXPECT_TRUE(statuses[0].second.executing);
}

// A same-task conflict the receiver wins: the loser may have missed the winner's announce, so
// the winner sends it again, to the loser only, and keeps its auction.
TEST(AnnounceAnswers, TheWinnerOfASameTaskConflictAnnouncesAgainToTheLoser) {
  Fixture f(std::make_shared<Gpr>(), "greedy");
  const auto announced = sent<Announce>(f.first);
  ASSERT_EQ(announced.size(), 1u) << "its policy auctions the cheapest task, a";
  const auto mine = announced[0].second;
  // r4 announces a at a higher cost: r3's auction wins.
  const auto out = f.deliver({f.msg("r4", Announce{"a", 30, 2, 9.0, {}, 0.0})});
  const auto again = sent<Announce>(out);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].first, "r4");
  EXPECT_EQ(again[0].second.auction, mine.auction);
  EXPECT_EQ(again[0].second.task, "a");
  EXPECT_TRUE(sent<Cancel>(out).empty()) << "its own auction goes on";
  EXPECT_TRUE(sent<Bid>(out).empty());
}

}  // namespace
