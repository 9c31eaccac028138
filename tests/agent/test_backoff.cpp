// docs/allocation.md, "Livelock and unbounded output", at one agent driven message by message:
// a robot backs off from a task whose execution failed on it, longer after each failure, and is
// not offered a task its type says it cannot begin as it stands (a gripper holding another item).
#include <demir/agent/agent.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace {

using namespace demir;
using namespace demir::protocol;

// Tasks about an object (relinfo `object`): begun only with an empty gripper or holding that
// object, as pickup and deliver say; an execution fails at once when `fails` is set.
class Gripping final : public TaskType {
 public:
  explicit Gripping(bool fails) : fails_(fails) {}
  void validate(const Task&, const Scenario&) const override {}
  [[nodiscard]] WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::string default_cost_function() const override { return "flat"; }
  [[nodiscard]] bool can_begin(const Task& task, const RobotState& robot) const override {
    return robot.held.empty() || robot.held == task.relinfo.string("object", "");
  }
  [[nodiscard]] std::unique_ptr<TaskExecution> start(const Task&, ExecutionContext&) const override {
    struct Exec final : TaskExecution {
      bool fails;
      explicit Exec(bool f) : fails(f) {}
      Progress step(ExecutionContext&) override {
        Progress p;
        if (fails) return p.failure("always fails");
        return p;
      }
    };
    return std::make_unique<Exec>(fails_);
  }

 private:
  bool fails_;
};
class Flat final : public CostFunction {
 public:
  [[nodiscard]] double cost(const CostQuery&) const override { return 3.0; }
};

struct Rig {
  Mission mission;
  Team team;
  std::unique_ptr<agent::Agent> agent;
  std::uint64_t seq{0};
  RobotState state;

  explicit Rig(bool fails, std::string held = "") {
    for (const char* id : {"dx", "dy"}) {
      Task t;
      t.id = id;
      t.type = "grip";
      t.slots = {Slot{}};
      t.relinfo = Params(YAML::Load(std::string("{object: ") + (id[1] == 'x' ? "x" : "y") + "}"), "m.yaml");
      mission.add(t);
    }
    mission.index();
    for (const char* r : {"r1", "r2"}) {
      RobotSpec spec;
      spec.id = r;
      spec.start = Pose2{};
      team.robots.push_back(spec);
    }
    agent::AgentSetup s;
    s.spec = team.robots[1];  // r2
    s.mission = &mission;
    s.team = &team;
    s.task_types["grip"] = std::make_shared<Gripping>(fails);
    s.cost_functions["grip"] = std::make_shared<Flat>();
    s.config.heartbeat_period = 1.0;
    s.config.failure_timeout = 1000.0;  // nobody is presumed failed here
    agent = std::make_unique<agent::Agent>(std::move(s));
    state.held = std::move(held);
    step(0.0);
  }
  agent::Outbox step(double now) {
    agent::Outbox out;
    agent->step(now, 0.1, state, out);
    return out;
  }
  agent::Outbox deliver(Body body, double now) {
    agent::Outbox out;
    agent->receive(now, std::vector<Message>{Message{kProtocolVersion, "r1", ++seq, now, std::move(body)}}, out);
    return out;
  }
  // Whether r2 bids when r1 announces `task` at `now`.
  bool bids(const std::string& task, double now) {
    const auto out = deliver(Announce{task, seq + 1, 1, 5.0, {}, 0.0}, now);
    for (const auto& m : out.messages)
      if (std::holds_alternative<Bid>(m.message.body)) return true;
    return false;
  }
  // r1 awards `task` to r2, whose execution then fails on its next step: the time it failed.
  double fail(const std::string& task, double now) {
    deliver(Award{task, seq + 1, {"r2"}, 3.0, 1}, now);
    const auto out = step(now);
    bool failed = false;
    for (const auto& e : out.events) failed = failed || (e.type == "task_failed" && e.task == task);
    EXPECT_TRUE(failed) << task << " at " << now;
    return now;
  }
};

TEST(Backoff, ARobotDoesNotBidForATaskItFailedUntilItsBackOffEndsAndEachFailureDoublesIt) {
  Rig rig(true);
  double t = 10.0;
  for (int k = 1; k <= 4; ++k) {
    const double failed = rig.fail("dx", t);
    const double wait = std::ldexp(1.0, k - 1);  // heartbeat_period x 2^(k-1)
    EXPECT_FALSE(rig.bids("dx", failed + wait - 0.05)) << "failure " << k;
    EXPECT_TRUE(rig.bids("dy", failed + wait - 0.05)) << "failure " << k << ": other tasks are not held back";
    rig.step(failed + wait);
    EXPECT_TRUE(rig.bids("dx", failed + wait)) << "failure " << k;
    t = failed + wait + 1.0;
  }
}

TEST(Backoff, ARobotHoldingAnItemBidsOnlyForTheTaskAboutThatItem) {
  Rig holding(false, "x");
  EXPECT_FALSE(holding.bids("dy", 1.0)) << "holding x, it could not grip y";
  EXPECT_TRUE(holding.bids("dx", 1.0)) << "it may carry on with x";
  Rig empty(false);
  EXPECT_TRUE(empty.bids("dy", 1.0));
}

}  // namespace
