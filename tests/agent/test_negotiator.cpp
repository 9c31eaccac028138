// One Agent driven message by message: the negotiator's rules where a whole run would not pin
// them down (which award wins a conflict, duplicates, reordering, finality).
#include <demir/agent/agent.hpp>
#include <demir/plugin/loader.hpp>

#include <gtest/gtest.h>

using namespace demir;
using namespace demir::protocol;

namespace {

// Instant tasks anywhere: the negotiation is all that matters here.
class Instant final : public TaskType {
 public:
  void validate(const Task&, const Scenario&) const override {}
  [[nodiscard]] std::string default_cost_function() const override { return "flat"; }
  [[nodiscard]] std::unique_ptr<TaskExecution> start(const Task&, ExecutionContext&) const override {
    struct Exec final : TaskExecution {
      Progress step(ExecutionContext&) override { return {Progress::Status::running, 0.0, 0, "", true}; }
    };
    return std::make_unique<Exec>();
  }
};
class Flat final : public CostFunction {
 public:
  [[nodiscard]] double cost(const CostQuery& q) const override { return q.task.id == "a" ? 5.0 : 7.0; }
};
// GPR as the gpr plugin defines it, so this test needs no plugin file.
class Gpr final : public TieBreakRule {
 public:
  [[nodiscard]] bool wins(const AuctionClaim& a, const AuctionClaim& b) const override {
    if (a.reqno != b.reqno) return a.reqno > b.reqno;
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.auctioneer < b.auctioneer;
  }
};

struct Fixture {
  Mission mission;
  Team team;
  std::unique_ptr<agent::Agent> agent;
  std::uint64_t seq{0};

  explicit Fixture(std::shared_ptr<TieBreakRule> rule = std::make_shared<Gpr>()) {
    for (auto [id, n] : {std::pair{"a", 2}, std::pair{"b", 3}, std::pair{"c", 1}, std::pair{"d", 1}}) {
      Task t;
      t.id = id;
      t.type = "instant";
      Slot slot;
      slot.count = n;
      t.slots = {slot};
      mission.add(t);
    }
    mission.index();
    for (const char* r : {"r1", "r2", "r3", "r4"}) {
      RobotSpec spec;
      spec.id = r;
      spec.start = Pose2{};
      team.robots.push_back(spec);
    }
    agent::AgentSetup s;
    s.spec = team.robots[2];  // r3
    s.mission = &mission;
    s.team = &team;
    s.task_types["instant"] = std::make_shared<Instant>();
    s.cost_functions["instant"] = std::make_shared<Flat>();
    s.tie_break = std::move(rule);
    s.config.heartbeat_period = 1.0;
    s.config.failure_timeout = 5.0;
    agent = std::make_unique<agent::Agent>(std::move(s));  // no policy: it only answers
    agent::Outbox out;
    agent->step(0.0, 0.1, RobotState{}, out);
  }
  Message msg(const std::string& from, Body body, std::uint64_t n = 0) {
    return Message{kProtocolVersion, from, n ? n : ++seq, 0.0, std::move(body)};
  }
  agent::Outbox deliver(std::vector<Message> inbox, double now = 0.0) {
    agent::Outbox out;
    agent->receive(now, inbox, out);
    return out;
  }
};

std::vector<Reply> replies(const agent::Outbox& out) {
  std::vector<Reply> r;
  for (const auto& m : out.messages)
    if (const auto* p = std::get_if<Reply>(&m.message.body)) r.push_back(*p);
  return r;
}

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
