#pragma once
// The runner's AgentEndpoint for an agent in another process: every call becomes one lockstep
// request to that agent over the WorldServer. An agent that does not answer in time (or whose
// connection is gone) is dead: from then on its robot gets a zero command and says nothing (a
// dead brain in a live body), which the other agents notice through their heartbeat timeout, as
// for any silent robot; lost() says when and why, for the summary.
#include <demir/distributed/world_server.hpp>
#include <demir/sim/agent_endpoint.hpp>

#include <string>

namespace demir::distributed {

class RemoteAgent final : public sim::AgentEndpoint {
 public:
  RemoteAgent(WorldServer& server, std::string robot) : server_(server), robot_(std::move(robot)) {}

  // Asks the agent to build itself standing at `start`; a refusal or no answer marks it dead.
  void start(const agent::AgentSetup& setup);

  RobotCommand step(double now, double dt, const RobotState& state, agent::Outbox& out) override;
  void receive(double now, const agent::Inbox& inbox, agent::Outbox& out) override;
  void quiet(double now, agent::Outbox& out) override;
  [[nodiscard]] bool busy() const override { return busy_; }
  [[nodiscard]] bool wants_step() const override { return wants_step_; }
  [[nodiscard]] bool dead() const { return dead_; }
  [[nodiscard]] std::string lost() const override { return dead_ ? why_ : std::string(); }

 private:
  // Sends the request and moves the reply's outbox into `out`; false when the agent is dead.
  bool call(double now, control::Request request, agent::Outbox& out, control::Reply* reply = nullptr);
  void die(double now, const std::string& reason);

  WorldServer& server_;
  std::string robot_;
  bool busy_{false};
  bool wants_step_{false};
  bool dead_{false};
  std::string why_;
};

// The runner's factory hook: one RemoteAgent per robot, started where the world placed it.
[[nodiscard]] sim::AgentFactory remote_agents(WorldServer& server);

}  // namespace demir::distributed
