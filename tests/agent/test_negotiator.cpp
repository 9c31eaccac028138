// One Agent driven message by message: the negotiator's rules where a whole run would not pin
// them down (which award wins a conflict, duplicates, reordering, finality).
#include "negotiator_fixture.hpp"

#include <demir/agent/agent.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

using namespace demir;
using namespace demir::protocol;

namespace {

using namespace demir::test;

TEST(Negotiator, BidsInEverySuitableAuctionWithItsCost) {
  Fixture f;
  const auto out = f.deliver({f.msg("r1", Announce{"a", 1, 2, 3.0, {}, 0.0}), f.msg("r2", Announce{"b", 1, 3, 4.0, {}, 0.0})});
  std::vector<Bid> bids;
  for (const auto& m : out.messages)
    if (const auto* b = std::get_if<Bid>(&m.message.body)) {
      bids.push_back(*b);
      EXPECT_EQ(m.to, b->auctioneer);
    }
  ASSERT_EQ(bids.size(), 2u);
  EXPECT_EQ(bids[0].task, "a");
  EXPECT_DOUBLE_EQ(bids[0].cost, 5.0);
  EXPECT_EQ(bids[1].task, "b");
  EXPECT_DOUBLE_EQ(bids[1].cost, 7.0);
}

TEST(Negotiator, GprConflictTakesTheTaskNeedingMoreRobots) {
  Fixture f;
  // Two awards in one round for different tasks: a needs 2 robots, b needs 3.
  const auto out = f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2}),
                              f.msg("r2", Award{"b", 1, {"r2", "r3", "r4"}, 7.0, 3})});
  const auto r = replies(out);
  ASSERT_EQ(r.size(), 2u);
  for (const auto& x : r) {
    if (x.task == "b") {
      EXPECT_TRUE(x.accept);
    } else {
      EXPECT_FALSE(x.accept);
      EXPECT_NE(x.reason.find("tie-break"), std::string::npos) << x.reason;
    }
  }
  EXPECT_EQ(f.agent->current_task(), "b");
}

TEST(Negotiator, TieBreakRuleIsThePluginsNotAHardCodedOne) {
  // A rule preferring fewer robots flips the outcome of the same conflict.
  class Fewer final : public TieBreakRule {
   public:
    [[nodiscard]] bool wins(const AuctionClaim& a, const AuctionClaim& b) const override { return a.reqno < b.reqno; }
  };
  Fixture f(std::make_shared<Fewer>());
  f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2}), f.msg("r2", Award{"b", 1, {"r2", "r3", "r4"}, 7.0, 3})});
  EXPECT_EQ(f.agent->current_task(), "a");
}

TEST(Negotiator, DuplicateMessageIsHandledOnce) {
  Fixture f;
  const auto award = f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2});
  const auto out = f.deliver({award, award});
  EXPECT_EQ(replies(out).size(), 1u);
  EXPECT_TRUE(replies(f.deliver({award})).empty());  // and again later: still a duplicate
}

TEST(Negotiator, ReorderedMessagesAreAllHandled) {
  Fixture f;
  // seq 5 arrives before seq 4: both are new, both count.
  const auto out = f.deliver({f.msg("r2", Announce{"b", 9, 3, 4.0, {}, 0.0}, 5), f.msg("r1", Announce{"a", 4, 2, 3.0, {}, 0.0}, 4)});
  int bids = 0;
  for (const auto& m : out.messages) bids += std::holds_alternative<Bid>(m.message.body);
  EXPECT_EQ(bids, 2);
}

TEST(Negotiator, RetransmittedAwardIsAcceptedAgainWithoutANewCommitment) {
  Fixture f;
  f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2})});
  const auto again = replies(f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2})}));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_TRUE(again[0].accept);
  EXPECT_EQ(f.agent->current_task(), "a");
}

TEST(Negotiator, AchievedTaskStaysAchieved) {
  Fixture f;
  f.deliver({f.msg("r1", Achieved{"a", {"r1", "r2"}})});
  // A stale announce, award and status afterwards change nothing.
  const auto out = f.deliver({f.msg("r2", Announce{"a", 3, 2, 1.0, {}, 0.0}), f.msg("r4", Award{"a", 2, {"r3", "r4"}, 1.0, 2}),
                              f.msg("r4", Status{0, 0, 0, "a", true, {{"a", 1, 9.0, 1.0, 2, {"r4"}}}, {}})});
  EXPECT_TRUE(replies(out).empty());
  for (const auto& m : out.messages) EXPECT_FALSE(std::holds_alternative<Bid>(m.message.body));
  EXPECT_EQ(f.agent->beliefs().task(0).state(), TaskState::achieved);
  EXPECT_EQ(f.agent->current_task(), "");
}

TEST(Negotiator, SilentRobotIsPresumedFailedAfterTheTimeout) {
  Fixture f;
  agent::Outbox out;
  // r3 hears r1 at t = 1, nobody else ever.
  f.agent->receive(1.0, {f.msg("r1", Status{})}, out);
  out = {};
  f.agent->step(5.5, 0.1, RobotState{}, out);
  std::vector<std::string> presumed;
  for (const auto& e : out.events)
    if (e.type == "robot_presumed_failed") presumed.push_back(e.robots.at(0));
  EXPECT_EQ(presumed, (std::vector<std::string>{"r2", "r4"}));
  out = {};
  f.agent->step(6.5, 0.1, RobotState{}, out);
  presumed.clear();
  for (const auto& e : out.events)
    if (e.type == "robot_presumed_failed") presumed.push_back(e.robots.at(0));
  EXPECT_EQ(presumed, std::vector<std::string>{"r1"});
}

TEST(Negotiator, BusyRobotBidsFromItsCurrentTaskAndQueuesTheAward) {
  Fixture f;
  // r1 awards solo task c to r3 (r1 itself not a member): r3 leads it.
  auto r = replies(f.deliver({f.msg("r1", Award{"c", 1, {"r3"}, 7.0, 1})}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].accept);
  EXPECT_EQ(f.agent->current_task(), "c");
  // While busy it still bids for d, flagged busy, counting what remains of c first.
  const auto out = f.deliver({f.msg("r2", Announce{"d", 1, 1, 9.0, {}, 0.0})});
  std::vector<Bid> bids;
  for (const auto& m : out.messages)
    if (const auto* b = std::get_if<Bid>(&m.message.body)) bids.push_back(*b);
  ASSERT_EQ(bids.size(), 1u);
  EXPECT_TRUE(bids[0].busy);
  EXPECT_DOUBLE_EQ(bids[0].cost, 7.0 + 7.0);
  // Awarded, it takes d as its next task and keeps doing c.
  r = replies(f.deliver({f.msg("r2", Award{"d", 1, {"r3"}, 14.0, 1})}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].accept);
  EXPECT_EQ(f.agent->current_task(), "c");
  // A third award while one is queued is declined.
  r = replies(f.deliver({f.msg("r4", Award{"a", 1, {"r3", "r4"}, 5.0, 2})}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].accept);
  // When c ends, d becomes current.
  f.deliver({f.msg("r4", Achieved{"c", {"r3"}})});
  EXPECT_EQ(f.agent->current_task(), "d");
}

}  // namespace

namespace {

std::optional<Status> heartbeat_of(const agent::Outbox& out) {
  for (const auto& m : out.messages)
    if (const auto* s = std::get_if<Status>(&m.message.body)) return *s;
  return std::nullopt;
}

// Issue 4: r1 auctions a (reqno 2) without being among the best bids, so it is not a member;
// r4 declines and r1 cannot refill, so it cancels. Before, the Cancel only freed the members'
// commitments: every belief kept a in execution by {r3, r4} (a Cancel from a non-member was not
// read as voiding the coalition), so nobody but r1 would ever select a again.
TEST(Negotiator, CancelFromAnAuctioneerOutsideItsCoalitionReopensTheTaskForAMember) {
  Fixture f;
  auto r = replies(f.deliver({f.msg("r1", Award{"a", 1, {"r3", "r4"}, 5.0, 2})}));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_TRUE(r[0].accept);
  ASSERT_EQ(f.agent->beliefs().task(0).state(), TaskState::in_execution);
  f.deliver({f.msg("r1", Cancel{"a", 1, "could not fill slots (r4 declined: lost the tie-break to b)"})});
  EXPECT_EQ(f.agent->current_task(), "");
  const auto& b = f.agent->beliefs();
  EXPECT_EQ(b.task(0).state(), TaskState::open);
  EXPECT_TRUE(b.task(0).coalition.empty());
  EXPECT_EQ(b.snapshot().robots[3].task, -1) << "r4 is still believed committed to a";
  // Its heartbeat no longer claims a.
  agent::Outbox out;
  f.agent->step(1.0, 0.1, RobotState{}, out);
  const auto s = heartbeat_of(out);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->task, "");
  EXPECT_TRUE(s->tasks.empty());
}

TEST(Negotiator, CancelFromAnAuctioneerOutsideItsCoalitionReopensTheTaskForAnObserver) {
  Fixture f;
  f.deliver({f.msg("r1", Award{"a", 1, {"r2", "r4"}, 5.0, 2})});
  ASSERT_EQ(f.agent->beliefs().task(0).state(), TaskState::in_execution);
  f.deliver({f.msg("r1", Cancel{"a", 1, "could not fill slots (r4 declined: presumed failed)"})});
  EXPECT_EQ(f.agent->beliefs().task(0).state(), TaskState::open);
  EXPECT_EQ(f.agent->beliefs().snapshot().robots[1].task, -1);
  EXPECT_EQ(f.agent->beliefs().snapshot().robots[3].task, -1);
}

TEST(Negotiator, CancelOfAnotherAuctionLeavesTheCoalitionAlone) {
  Fixture f;
  f.deliver({f.msg("r1", Award{"a", 1, {"r2", "r4"}, 5.0, 2})});
  // r1's Cancel of an older auction (id 7), and r2's of one it never awarded: neither formed a.
  f.deliver({f.msg("r1", Cancel{"a", 7, "same-task conflict: r2 bids lower"})});
  f.deliver({f.msg("r4", Cancel{"c", 3, "could not fill slots"})});
  EXPECT_EQ(f.agent->beliefs().task(0).state(), TaskState::in_execution);
  EXPECT_EQ(f.agent->beliefs().task(0).coalition, (std::vector<int>{1, 3}));
}

// A re-recruit that finds nobody leaves the kept coalition holding its task (before, an
// observer reopened it on the leader's Cancel and could announce a competing coalition).
TEST(Negotiator, FailedReRecruitKeepsTheCoalitionInTheBeliefs) {
  Fixture f;
  f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r2"}, 5.0, 2})});
  f.deliver({f.msg("r1", Announce{"a", 9, 3, 5.0, {"r1", "r2"}, 0.0})});  // reqno 3 now
  f.deliver({f.msg("r1", Cancel{"a", 9, "could not fill slots"})});
  EXPECT_EQ(f.agent->beliefs().task(0).state(), TaskState::in_execution);
  EXPECT_EQ(f.agent->beliefs().task(0).coalition, (std::vector<int>{0, 1}));
}

// An award it declines (committed elsewhere) must not overwrite its own commitment in the
// beliefs: the selection reads robots[self].task as "my task".
TEST(Negotiator, DeclinedAwardLeavesItsOwnCommitmentInTheBeliefs) {
  Fixture f;
  f.deliver({f.msg("r1", Award{"c", 1, {"r3"}, 7.0, 1})});
  ASSERT_EQ(f.agent->current_task(), "c");
  f.deliver({f.msg("r2", Award{"a", 2, {"r2", "r3"}, 5.0, 2})});  // queued as next
  const auto r = replies(f.deliver({f.msg("r4", Award{"b", 3, {"r3", "r4", "r1"}, 7.0, 3})}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].accept);
  EXPECT_EQ(f.agent->beliefs().snapshot().robots[2].task, 2) << "self's belief no longer names c (index 2)";
}

}  // namespace

namespace {

// docs/allocation.md, "Commitments": a different-task conflict across rounds is resolved by
// declining, even when the tie-break rule would prefer the later award (b needs 3 robots, a 2),
// because the first coalition has formed around this robot.
TEST(Negotiator, LaterAwardIsDeclinedByAMemberOfACoalition) {
  Fixture f;
  ASSERT_TRUE(replies(f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2})})).at(0).accept);
  const auto r = replies(f.deliver({f.msg("r2", Award{"b", 1, {"r2", "r3", "r4"}, 7.0, 3})}));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].accept);
  EXPECT_EQ(r[0].reason, "committed elsewhere");
  EXPECT_EQ(f.agent->current_task(), "a");
  EXPECT_EQ(f.agent->beliefs().snapshot().robots[2].task, 0);
  // Its heartbeat still names a only.
  agent::Outbox out;
  f.agent->step(1.0, 0.1, RobotState{}, out);
  const auto s = heartbeat_of(out);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->task, "a");
}

}  // namespace

namespace {

// The award and the cancel of one auction in the same round (PSPLIB j305_10, issue 4): the
// Cancel voids the pending Award, so the robot neither commits nor accepts.
TEST(Negotiator, CancelInTheSameRoundVoidsTheAward) {
  Fixture f;
  const auto out = f.deliver({f.msg("r1", Award{"a", 1, {"r1", "r3"}, 5.0, 2}),
                              f.msg("r1", Cancel{"a", 1, "could not fill slots (r2 declined: lost the tie-break to b)"})});
  EXPECT_TRUE(replies(out).empty());
  EXPECT_EQ(f.agent->current_task(), "");
  EXPECT_EQ(f.agent->beliefs().task(0).state(), TaskState::open);
}

}  // namespace
