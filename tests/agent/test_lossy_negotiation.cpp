// The agent over a radio that delays and loses (issue 14, item 2): a live robot is not presumed
// failed for a run of lost keepalives the measured loss makes likely, and is once it is silent
// past the detector's bound; an auction short of bids repeats its announce each heartbeat, and a
// bidder answers a repeat with its bid again.
#include "negotiator_fixture.hpp"

#include <gtest/gtest.h>

namespace demir::test {
namespace {

constexpr double kDelay = 1.5;  // latency 1 s + jitter 0.5 s

bool presumed(const agent::Outbox& out, const std::string& robot) {
  for (const auto& e : out.events)
    if (e.type == "robot_presumed_failed" && e.robots == std::vector<std::string>{robot}) return true;
  return false;
}

// r1, r2 and r4 broadcast a keepalive every second until `r1_silent_from`, three in ten lost
// (r1 stays silent after that); r3 steps every 0.5 s until `until`. When r3 presumed r1 failed
// (or -1).
double presumption_time(double loss_in_ten, double r1_silent_from, double until) {
  Fixture f({}, "", kDelay);
  std::uint64_t cast = 0;
  for (double t = 0.5; t <= until; t += 0.5) {
    if (std::fmod(t, 1.0) == 0.0) {
      ++cast;
      std::vector<Message> inbox;
      if (static_cast<double>(cast % 10) >= loss_in_ten)
        for (const char* r : {"r1", "r2", "r4"})
          if (std::string(r) != "r1" || t < r1_silent_from) inbox.push_back(Message{kProtocolVersion, r, ++f.seq, t, Status{}, cast});
      f.deliver(inbox, t);
    }
    agent::Outbox out;
    f.agent->step(t, 0.5, RobotState{}, out);
    if (presumed(out, "r1")) return t;
  }
  return -1;
}

TEST(LossyRadio, ALiveRobotIsNotPresumedFailedForARunOfLostKeepalivesTheLossMakesLikely) {
  // Loss-free: silence past failure_timeout (5 s) after the last keepalive, at 59 s, is a failure.
  const double clean = presumption_time(0, 60, 90);
  EXPECT_GT(clean, 64.0);
  EXPECT_LE(clean, 65.0);
  // 30 % loss: 8 s of silence (0.3^8 = 7e-5 per pair and period) is not; 20 s (the cap) is.
  const double lossy = presumption_time(3, 60, 90);
  EXPECT_GT(lossy, 67.0) << "presumed failed after " << lossy - 59 << " s of silence";
  EXPECT_NE(lossy, -1.0) << "never presumed failed: a crash must still be noticed";
  EXPECT_LE(lossy, 59.0 + agent::FailureDetector::kMaxTimeoutFactor * 5.0 + 0.5);
}

TEST(LossyRadio, AnAuctionShortOfBidsRepeatsItsAnnounceEachHeartbeatUntilItCanFill) {
  Fixture f(std::make_shared<Gpr>(), "greedy", kDelay);
  const auto opened = sent<Announce>(f.first);
  ASSERT_EQ(opened.size(), 1u);
  const Announce a = opened[0].second;
  ASSERT_EQ(a.task, "a") << "the cheapest task: it needs two robots";
  ASSERT_GT(a.deadline, 2.0) << "an auction window over a slow radio";
  agent::Outbox beat;
  f.agent->step(1.0, 0.1, RobotState{}, beat);
  const auto again = sent<Announce>(beat);
  ASSERT_EQ(again.size(), 1u) << "short of a bid at the heartbeat: it says so again";
  EXPECT_EQ(again[0].first, "");
  EXPECT_EQ(again[0].second, a) << "the same auction, the same deadline";
  // A bid fills it: the next heartbeat says nothing more of it.
  f.deliver({f.msg("r1", Bid{"a", a.auction, "r3", 6.0, false})}, 1.5);
  agent::Outbox next;
  f.agent->step(2.0, 0.1, RobotState{}, next);
  EXPECT_TRUE(sent<Announce>(next).empty());
}

TEST(LossyRadio, ABidderAnswersARepeatedAnnounceWithItsBidAgainButLogsOneBid) {
  Fixture f({}, "", kDelay);
  const Announce a{"c", 7, 1, 9.0, {}, 10.0};
  const auto first = f.deliver({f.msg("r1", a)}, 1.0);
  ASSERT_EQ(sent<Bid>(first).size(), 1u);
  const auto repeat = f.deliver({f.msg("r1", a)}, 2.0);
  const auto bids = sent<Bid>(repeat);
  ASSERT_EQ(bids.size(), 1u) << "its first bid may have been lost";
  EXPECT_EQ(bids[0].first, "r1");
  EXPECT_EQ(bids[0].second.auction, 7u);
  for (const auto& e : repeat.events) EXPECT_NE(e.type, "bid") << "the event log has one bid per auction";
}

// A window longer than failure_timeout (a lossy radio's repeats, relays' hops): r3 bid in r1's
// auction of a, which can fill its slots and so is not announced again. r3 used to forget it
// failure_timeout after hearing it, open an auction of a of its own, and decline the Award it had
// bid for; two auctioneers that each needed the other did so in turns (campaign seed 1, run6585:
// 23 % loss, a 14 s window, 100 s lost). It keeps it until the deadline and a round trip.
TEST(LossyRadio, ABidderRemembersAnAuctionUntilItsDeadlineAndOpensNoneOfItsOwnMeanwhile) {
  Fixture f(std::make_shared<Gpr>(), "greedy", kDelay);
  ASSERT_EQ(sent<Announce>(f.first).size(), 1u);
  ASSERT_EQ(sent<Announce>(f.first)[0].second.task, "a");
  // r1's announce of a is cheaper: r3 withdraws its own and bids in r1's, open until t = 20 s.
  const auto conflict = f.deliver({f.msg("r1", Announce{"a", 50, 2, 4.0, {}, 20.0})}, 0.5);
  ASSERT_EQ(sent<Bid>(conflict).size(), 1u);
  for (double t = 1.0; t <= 15.0; t += 0.5) {
    auto out = f.deliver({f.msg("r1", Status{}), f.msg("r2", Status{}), f.msg("r4", Status{})}, t);
    f.agent->step(t, 0.1, RobotState{}, out);
    f.agent->quiet(t, out);
    for (const auto& e : out.events) EXPECT_NE(e.type, "auction_opened") << "at t = " << t << ": " << e.task;
  }
  // r1's Award comes before its deadline: taken.
  const auto award = f.deliver({f.msg("r1", Award{"a", 50, {"r1", "r3"}, 5.0, 2})}, 16.0);
  ASSERT_EQ(replies(award).size(), 1u);
  EXPECT_TRUE(replies(award)[0].accept) << replies(award)[0].reason;
}

}  // namespace
// r3 auctions a (two robots) and leads [r1, r3]; r1 then presumes r3 failed during a loss burst
// and says, in a Status sent after it accepted, that it holds a in a coalition of its own. It
// never sends r3 its Ready: r3 counts it lost and regathers, instead of waiting on it for good
// while r1 re-recruits a task r3 holds (campaign seed 1, run1158: 15 % loss, time limit).
TEST(LossyRadio, ALeaderWhoseMemberSaysItHoldsTheTaskWithoutItRegathers) {
  Fixture f(std::make_shared<Gpr>(), "greedy");
  const auto opened = sent<Announce>(f.first);
  ASSERT_EQ(opened.size(), 1u);
  const Announce a = opened[0].second;
  ASSERT_EQ(a.task, "a");
  f.deliver({f.msg("r1", Bid{"a", a.auction, "r3", 6.0, false})}, 0.0);
  agent::Outbox closed;
  f.agent->quiet(0.0, closed);
  ASSERT_EQ(sent<Award>(closed).size(), 1u);
  ASSERT_EQ(sent<Award>(closed)[0].second.members, (std::vector<std::string>{"r1", "r3"}));
  f.deliver({f.msg("r1", Reply{"a", a.auction, "r3", true, ""})}, 0.5);
  Status s;
  s.task = "a";
  s.tasks.push_back(TaskInfo{"a", static_cast<int>(TaskState::in_execution), 10.0, 6.0, 2, {"r1"}});
  const auto out = f.deliver({Message{kProtocolVersion, "r1", ++f.seq, 8.0, s, 1}}, 8.0);
  const auto regather = sent<Announce>(out);
  ASSERT_EQ(regather.size(), 1u) << "r3 must regather without r1";
  EXPECT_EQ(regather[0].second.members, (std::vector<std::string>{"r3"}));
}

}  // namespace demir::test
