// The relaying rule (agent/relayer.hpp; docs/allocation.md, Partial connectivity): what a robot
// passes on, and when relaying is on.
#include <demir/agent/relayer.hpp>
#include <demir/protocol/codec.hpp>

#include <gtest/gtest.h>

#include <limits>

namespace demir::agent {
namespace {

protocol::Message sent_at(double t, protocol::Body body) {
  protocol::Message m;
  m.sender = "r1", m.seq = 4, m.time = t, m.body = std::move(body);
  return m;
}

TEST(Relayer, PassesOnABroadcastOnceMoreUntilTheHopLimit) {
  const Relayer r(3, 2, 2.0, 5.0);
  const auto m = sent_at(10.0, protocol::Status{});
  const auto first = r.pass_on(m, protocol::encode(m), "", 0, "r2", 10.0);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->hops, 1u);
  EXPECT_EQ(protocol::decode(first->message).message->sender, "r1");
  EXPECT_TRUE(r.pass_on(m, first->message, "", 1, "r2", 10.0));
  EXPECT_FALSE(r.pass_on(m, first->message, "", 2, "r2", 10.0)) << "two hops is the limit";
}

TEST(Relayer, NeverPassesOnWhatIsStaleOrForItselfOrADirectUnicast) {
  const Relayer r(3, 4, 2.0, 5.0);
  const auto m = sent_at(10.0, protocol::Bid{"t", 1, "r3", 1.0, false});
  const auto bytes = protocol::encode(m);
  EXPECT_FALSE(r.pass_on(m, bytes, "r3", 0, "r2", 10.0)) << "a unicast heard directly reached its addressee";
  EXPECT_FALSE(r.pass_on(m, bytes, "r2", 1, "r2", 10.0)) << "addressed to this robot";
  EXPECT_FALSE(r.pass_on(m, bytes, "r3", 1, "r2", 15.5)) << "older than the age limit";
  EXPECT_TRUE(r.pass_on(m, bytes, "r3", 1, "r2", 14.0));
}

TEST(Relayer, UnicastsGoDirectlyOnlyToRobotsHeardDirectlyOfLate) {
  Relayer r(3, 2, 2.0, 5.0);
  EXPECT_FALSE(r.neighbour(1, 0.0)) << "never heard";
  r.heard_directly(1, 3.0);
  EXPECT_TRUE(r.neighbour(1, 5.0));
  EXPECT_FALSE(r.neighbour(1, 5.5));
  EXPECT_TRUE(Relayer(3, 0, 2.0, 5.0).neighbour(1, 0.0)) << "relaying off: every unicast goes directly";
}

TEST(Relayer, OnByDefaultOnlyWhenTheRadioDoesNotReachAcrossTheArena) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(relay_hops(-1, 4, inf, 7.07), 0u);
  EXPECT_EQ(relay_hops(-1, 4, 8.0, 7.07), 0u);
  EXPECT_EQ(relay_hops(-1, 4, 3.5, 7.07), 3u);    // every other robot of the team
  EXPECT_EQ(relay_hops(-1, 41, 3.5, 7.07), 4u);   // a chain across the arena (3 hops) and one more
  EXPECT_EQ(relay_hops(-1, 41, 0.1, 7.07), 16u);  // at most 16
  EXPECT_EQ(relay_hops(-1, 2, 1.0, 7.07), 0u);    // nobody to relay through
  EXPECT_EQ(relay_hops(0, 4, 3.5, 7.07), 0u);     // asked off
  EXPECT_EQ(relay_hops(5, 4, inf, 7.07), 5u);     // asked on
}

}  // namespace
}  // namespace demir::agent
