#pragma once
// One Agent (r3 of r1..r4) driven message by message, without a selection policy: it only
// answers. Tasks a (2 robots), b (3), c and d (1 each); costs 5 for a, 7 otherwise; GPR.
#include <demir/agent/agent.hpp>
#include <demir/selection/selection_policy.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace demir::test {

using namespace demir::protocol;

// Instant tasks anywhere: the negotiation is all that matters here.
class Instant final : public TaskType {
 public:
  void validate(const Task&, const Scenario&) const override {}
  [[nodiscard]] std::string default_cost_function() const override { return "flat"; }
  [[nodiscard]] WorldFeatures world_needs() const override { return {}; }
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

  agent::Outbox first;  // what its first step said (with a policy: its first announce)

  // `delivery_delay`: the transport's worst delay (0: instant delivery, auctions close in the quiet round).
  explicit Fixture(std::shared_ptr<TieBreakRule> rule = std::make_shared<Gpr>(), const std::string& policy = "",
                   double delivery_delay = 0.0) {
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
    s.delivery_delay = delivery_delay;
    if (!policy.empty()) s.policy = selection::make_selection_policy(policy, Params());
    agent = std::make_unique<agent::Agent>(std::move(s));  // no policy: it only answers
    agent->step(0.0, 0.1, RobotState{}, first);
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

// Every message of type T it sent, with its addressee ("" = broadcast).
template <class T>
std::vector<std::pair<std::string, T>> sent(const agent::Outbox& out) {
  std::vector<std::pair<std::string, T>> r;
  for (const auto& m : out.messages)
    if (const auto* p = std::get_if<T>(&m.message.body)) r.emplace_back(m.to, *p);
  return r;
}

inline std::vector<Reply> replies(const agent::Outbox& out) {
  std::vector<Reply> r;
  for (const auto& m : out.messages)
    if (const auto* p = std::get_if<Reply>(&m.message.body)) r.push_back(*p);
  return r;
}

}  // namespace demir::test
