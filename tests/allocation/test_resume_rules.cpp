// One Agent driven message by message: which saved states it trusts (docs/allocation.md,
// Resuming a task), that its fresh execution takes the trusted one up (event task_resumed), and
// that its own statuses then carry the resumed execution's state.
#include <demir/agent/agent.hpp>

#include <gtest/gtest.h>

#include <charconv>
#include <stdexcept>

using namespace demir;
using namespace demir::protocol;

namespace {

// Counts its steps; the count is its state. Refuses anything but "n=<count>" (and throws on
// "throw", as a buggy plugin might).
class Counter final : public TaskType {
 public:
  void validate(const Task&, const Scenario&) const override {}
  [[nodiscard]] std::string default_cost_function() const override { return "flat"; }
  [[nodiscard]] WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::unique_ptr<TaskExecution> start(const Task&, ExecutionContext&) const override {
    struct Exec final : TaskExecution {
      int n{0};
      Progress step(ExecutionContext&) override {
        ++n;
        return {Progress::Status::running, 0.0, 0, "", true};
      }
      [[nodiscard]] std::string save() const override { return "n=" + std::to_string(n); }
      bool restore(const std::string& saved) override {
        int v = 0;
        if (saved == "throw") throw std::runtime_error("a plugin bug");
        if (saved.rfind("n=", 0) != 0) return false;
        const auto [end, ec] = std::from_chars(saved.data() + 2, saved.data() + saved.size(), v);
        if (ec != std::errc() || end != saved.data() + saved.size()) return false;
        n = v;
        return true;
      }
    };
    return std::make_unique<Exec>();
  }
};
class Flat final : public CostFunction {
 public:
  [[nodiscard]] double cost(const CostQuery&) const override { return 5.0; }
};

struct Fixture {
  Mission mission;
  Team team;
  std::unique_ptr<agent::Agent> agent;
  std::uint64_t seq{0};
  double now{0.0};

  Fixture() {
    Task t;
    t.id = "a";
    t.type = "counter";
    t.slots = {Slot{}};
    mission.add(t);
    mission.index();
    for (const char* r : {"r1", "r2", "r3"}) {
      RobotSpec spec;
      spec.id = r;
      spec.start = Pose2{};
      team.robots.push_back(spec);
    }
    agent::AgentSetup s;
    s.spec = team.robots[2];  // r3
    s.mission = &mission;
    s.team = &team;
    s.task_types["counter"] = std::make_shared<Counter>();
    s.cost_functions["counter"] = std::make_shared<Flat>();
    s.config.heartbeat_period = 1.0;
    s.config.failure_timeout = 30.0;  // nobody is presumed failed here
    agent = std::make_unique<agent::Agent>(std::move(s));  // no policy: it only answers
    step(0.0);
  }
  // A status from `from` at time `sent`: executing (or not) task a with `members`, state `saved`.
  Message status(const std::string& from, double sent, std::vector<std::string> members, std::string saved,
                 bool executing = true) {
    Status s;
    s.task = "a", s.executing = executing;
    s.tasks.push_back({"a", 1, 50.0, 5.0, 1, std::move(members), std::move(saved)});
    return Message{kProtocolVersion, from, ++seq, sent, std::move(s)};
  }
  Message msg(const std::string& from, Body body) { return Message{kProtocolVersion, from, ++seq, now, std::move(body)}; }
  agent::Outbox deliver(std::vector<Message> inbox) {
    agent::Outbox out;
    agent->receive(now, inbox, out);
    return out;
  }
  agent::Outbox step(double t) {
    now = t;
    agent::Outbox out;
    agent->step(t, 0.1, RobotState{}, out);
    return out;
  }
  // r2 awards task a to r3 alone; r3's next step starts its execution. The task_resumed events.
  std::vector<agent::Event> take_over() {
    now = 5.0;
    deliver({msg("r2", Award{"a", 9, {"r3"}, 5.0, 1})});
    EXPECT_EQ(agent->current_task(), "a");
    std::vector<agent::Event> resumed;
    for (const auto& e : step(5.1).events)
      if (e.type == "task_resumed") resumed.push_back(e);
    return resumed;
  }
  // The saved state in r3's next status: the heartbeat at 6.2 comes before that tick's step.
  std::string next_saved() {
    for (double t : {6.2, 7.3})
      for (const auto& o : step(t).messages)
        if (const auto* s = std::get_if<Status>(&o.message.body); s && !s->tasks.empty()) return s->tasks[0].saved;
    ADD_FAILURE() << "r3 sent no status with its task";
    return {};
  }
};

TEST(ResumeRules, TakesUpTheStateOfTheRobotThatWasExecuting) {
  Fixture f;
  f.deliver({f.status("r1", 1.0, {"r1"}, "n=40")});
  const auto resumed = f.take_over();
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].task, "a");
  EXPECT_EQ(resumed[0].robots, std::vector<std::string>{"r3"});
  EXPECT_EQ(resumed[0].by, "r1");
  EXPECT_DOUBLE_EQ(resumed[0].t, 5.1);
  // Its own status (at its next heartbeat, after one step) carries the resumed state on.
  const auto saved = f.next_saved();
  EXPECT_EQ(saved, "n=41");
}

TEST(ResumeRules, WithoutASavedStateItStartsAfresh) {
  Fixture f;
  EXPECT_TRUE(f.take_over().empty());
  const auto saved = f.next_saved();
  EXPECT_EQ(saved, "n=1");
}

TEST(ResumeRules, IgnoresAStateFromARobotOutsideTheCoalition) {
  Fixture f;
  f.deliver({f.status("r2", 1.0, {"r1"}, "n=40")});  // r2 reports r1's execution: not its own
  EXPECT_TRUE(f.take_over().empty());
}

TEST(ResumeRules, IgnoresAStateOfACoalitionThatHasNotStarted) {
  Fixture f;
  f.deliver({f.status("r1", 1.0, {"r1"}, "n=40", false)});
  EXPECT_TRUE(f.take_over().empty());
}

TEST(ResumeRules, TheNewestStateWinsWhateverOrderItArrives) {
  Fixture f;
  // r2 executed after r1 (a takeover); r1's older status is delivered late.
  f.deliver({f.status("r2", 3.0, {"r2"}, "n=60"), f.status("r1", 2.0, {"r1"}, "n=40")});
  const auto resumed = f.take_over();
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_EQ(resumed[0].by, "r2");
  const auto saved = f.next_saved();
  EXPECT_EQ(saved, "n=61");
}

TEST(ResumeRules, AFailedExecutionIsNotResumed) {
  Fixture f;
  f.deliver({f.status("r1", 1.0, {"r1"}, "n=40")});
  f.now = 2.0;
  f.deliver({f.msg("r1", Failed{"a", {"r1"}, "stuck"})});
  // A status sent before the failure, arriving after it, does not bring the state back.
  f.deliver({f.status("r2", 1.5, {"r2"}, "n=30")});
  EXPECT_TRUE(f.take_over().empty());
}

TEST(ResumeRules, AStateTheTypeRefusesStartsAfresh) {
  Fixture f;
  f.deliver({f.status("r1", 1.0, {"r1"}, "n=forty")});
  EXPECT_TRUE(f.take_over().empty());
  const auto saved = f.next_saved();
  EXPECT_EQ(saved, "n=1");
}

TEST(ResumeRules, ARestoreThatThrowsStartsAfresh) {
  // The state came from a peer: a plugin throwing on it must not take the robot down.
  Fixture f;
  f.deliver({f.status("r1", 1.0, {"r1"}, "throw")});
  EXPECT_TRUE(f.take_over().empty());
  EXPECT_EQ(f.next_saved(), "n=1");
}

}  // namespace
