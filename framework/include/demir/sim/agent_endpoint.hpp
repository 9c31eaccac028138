#pragma once
// Where a robot's agent lives, as the runner sees it. The runner drives every robot through
// exactly these calls; LocalAgent runs the agent in this process (demir run), and the
// distributed tools supply an endpoint that forwards each call to an agent process
// (demir world, docs/distributed.md). Nothing else about the agent is visible to the runner.
#include <demir/agent/agent.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace demir::sim {

class DEMIR_API AgentEndpoint {
 public:
  virtual ~AgentEndpoint();
  virtual RobotCommand step(double now, double dt, const RobotState& state, agent::Outbox& out) = 0;
  virtual void receive(double now, const agent::Inbox& inbox, agent::Outbox& out) = 0;
  virtual void quiet(double now, agent::Outbox& out) = 0;
  // Whether the agent holds a task after the last call (the summary's busy/idle split).
  [[nodiscard]] virtual bool busy() const = 0;
  // Whether, after the last call, it holds a commitment made at this instant whose execution
  // has not been stepped (Agent::wants_step): the runner steps it again at the same instant.
  [[nodiscard]] virtual bool wants_step() const = 0;
  // Why and when the agent was lost for good (its process died or went silent), "" while it
  // answers; the summary records it (robots.ID.agent_lost).
  [[nodiscard]] virtual std::string lost() const { return {}; }
};

// The agent in this process.
class DEMIR_API LocalAgent final : public AgentEndpoint {
 public:
  explicit LocalAgent(agent::AgentSetup setup) : agent_(std::move(setup)) {}
  RobotCommand step(double now, double dt, const RobotState& state, agent::Outbox& out) override {
    return agent_.step(now, dt, state, out);
  }
  void receive(double now, const agent::Inbox& inbox, agent::Outbox& out) override {
    agent_.receive(now, inbox, out);
  }
  void quiet(double now, agent::Outbox& out) override { agent_.quiet(now, out); }
  [[nodiscard]] bool busy() const override { return agent_.busy(); }
  [[nodiscard]] bool wants_step() const override { return agent_.wants_step(); }
  [[nodiscard]] agent::Agent& agent() { return agent_; }

 private:
  agent::Agent agent_;
};

// Makes one robot's endpoint from the setup the runner built for it (spec with the start pose
// the world chose, the run's plugins). A remote endpoint may use only setup.spec.
using AgentFactory = std::function<std::unique_ptr<AgentEndpoint>(agent::AgentSetup setup)>;

}  // namespace demir::sim
