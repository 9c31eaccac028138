// The runner's agent endpoint seam (demir/sim/agent_endpoint.hpp): agents supplied through
// RunOptions::agents are driven exactly like the built-in local ones, so a recording endpoint
// in front of each local agent gives byte-identical outputs and sees every call the runner makes.
#include "sim/sim_fixture.hpp"

#include <demir/sim/agent_endpoint.hpp>

#include <gtest/gtest.h>

#include <map>

namespace {

using demir::test::slurp;

struct Calls {
  std::map<std::string, int> steps, resteps, receives, quiets, messages_in;
  int unasked_resteps{0};  // a second step at one instant that the agent did not want
  std::map<std::string, demir::Pose2> starts;
  std::vector<std::string> order;  // robot of every step call, in call order
};

class Recording final : public demir::sim::AgentEndpoint {
 public:
  Recording(demir::agent::AgentSetup setup, Calls& calls) : id_(setup.spec.id), local_(std::move(setup)), calls_(calls) {}
  demir::RobotCommand step(double now, double dt, const demir::RobotState& state, demir::agent::Outbox& out) override {
    ++calls_.steps[id_];
    calls_.order.push_back(id_);
    if (now == last_step_) {
      ++calls_.resteps[id_];
      if (!local_.wants_step()) ++calls_.unasked_resteps;
    }
    last_step_ = now;
    return local_.step(now, dt, state, out);
  }
  void receive(double now, const demir::agent::Inbox& inbox, demir::agent::Outbox& out) override {
    ++calls_.receives[id_];
    calls_.messages_in[id_] += static_cast<int>(inbox.size());
    local_.receive(now, inbox, out);
  }
  void quiet(double now, demir::agent::Outbox& out) override {
    ++calls_.quiets[id_];
    local_.quiet(now, out);
  }
  [[nodiscard]] bool busy() const override { return local_.busy(); }
  [[nodiscard]] bool wants_step() const override { return local_.wants_step(); }

 private:
  std::string id_;
  double last_step_{-1.0};
  demir::sim::LocalAgent local_;
  Calls& calls_;
};

TEST(EndpointSeam, RecordingEndpointsGiveTheSameRunAsLocalAgents) {
  const auto cfg = demir::test::warmup();
  demir::sim::RunOptions plain;
  plain.out_dir = demir::test::out_dir("seam_local");
  plain.deterministic_summary = true;
  const auto a = demir::test::run_and_check(cfg, plain, demir::test::sim_loader(), plain.out_dir);

  Calls calls;
  demir::sim::RunOptions seam = plain;
  seam.out_dir = demir::test::out_dir("seam_recorded");
  seam.agents = [&calls](demir::agent::AgentSetup setup) -> std::unique_ptr<demir::sim::AgentEndpoint> {
    calls.starts[setup.spec.id] = setup.spec.start.value();
    return std::make_unique<Recording>(std::move(setup), calls);
  };
  const auto b = demir::test::run_and_check(cfg, seam, demir::test::sim_loader(), seam.out_dir);

  ASSERT_TRUE(a.achieved) << a.reason;
  EXPECT_TRUE(b.achieved) << b.reason;
  EXPECT_EQ(a.end_time, b.end_time);
  for (const char* f : {"events.jsonl", "summary.json", "trajectories.csv"})
    EXPECT_EQ(slurp(plain.out_dir / f), slurp(seam.out_dir / f)) << f << " differs through the seam";

  // The factory made one endpoint per robot, at the pose the world chose (warmup's config poses).
  ASSERT_EQ(calls.starts.size(), cfg.team.robots.size());
  for (const auto& r : cfg.team.robots) {
    EXPECT_DOUBLE_EQ(calls.starts.at(r.id).position.x(), r.start->position.x()) << r.id;
    EXPECT_DOUBLE_EQ(calls.starts.at(r.id).position.y(), r.start->position.y()) << r.id;
  }
  // Every robot stepped once per tick, in team order, and again at an instant only when it had
  // just committed (Agent::wants_step); messages reached every endpoint.
  const long ticks = std::lround(a.end_time / cfg.time_step) + 1;
  EXPECT_EQ(calls.unasked_resteps, 0);
  int resteps = 0;
  for (const auto& r : cfg.team.robots) {
    EXPECT_EQ(calls.steps[r.id] - calls.resteps[r.id], ticks) << r.id;
    resteps += calls.resteps[r.id];
    EXPECT_GT(calls.receives[r.id], 0) << r.id;
    EXPECT_GT(calls.messages_in[r.id], 0) << r.id;
    EXPECT_GE(calls.quiets[r.id], ticks) << r.id << ": quiet is called at least once per tick";
  }
  EXPECT_GT(resteps, 0) << "warmup forms coalitions during message rounds: some robot steps again";
  ASSERT_GE(calls.order.size(), cfg.team.robots.size());
  for (std::size_t i = 0; i < cfg.team.robots.size(); ++i) EXPECT_EQ(calls.order[i], cfg.team.robots[i].id);
}

}  // namespace
