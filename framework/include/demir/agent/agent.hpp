#pragma once
// One robot's agent (Sec. IV-C, IV-D): beliefs, selection policy, Contract-Net negotiation,
// membership and precaution routines, execution. It sees the world only through its own RobotState and
// others only through messages. The runner (or, later, a robot process) drives it:
//
//   step(now, dt, state, out)   once per tick: timeouts, heartbeat, execution, selection;
//                               returns the RobotCommand for the next world step
//   receive(now, inbox, out)    once per message round with what arrived
//   quiet(now, out)             when a round delivered nothing: closes deadline-0 auctions and
//                               decides again on what the round brought
//   wants_step()                after the rounds: a commitment made at this instant whose
//                               execution has not been stepped; the runner steps it again at
//                               the same instant, so a coalition formed now starts now
//
// Everything it says goes into `out` (messages to send, events to log). docs/allocation.md
// gives every rule it follows.
#include <demir/agent/belief_view.hpp>
#include <demir/agent/beliefs.hpp>
#include <demir/agent/event.hpp>
#include <demir/agent/executor.hpp>
#include <demir/agent/failure_detector.hpp>
#include <demir/agent/message_ids.hpp>
#include <demir/agent/relayer.hpp>
#include <demir/config/run_config.hpp>
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/protocol/message.hpp>
#include <demir/selection/selection_policy.hpp>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace demir::agent {

struct AgentSetup {
  RobotSpec spec;
  const Mission* mission{nullptr};  // indexed; outlives the agent
  const Team* team{nullptr};
  std::map<std::string, std::shared_ptr<TaskType>> task_types;          // by task type id
  std::map<std::string, std::shared_ptr<CostFunction>> cost_functions;  // by task type id
  std::shared_ptr<TieBreakRule> tie_break;
  std::unique_ptr<selection::SelectionPolicy> policy;
  AgentConfig config;
  bool spatial{true};  // the world's Features::spatial
  // s, the transport's Transport::max_delivery_delay(): the negotiation windows derive from it
  // (docs/allocation.md, Timing).
  double delivery_delay{0.0};
  // m, the transport's Transport::range(): shorter than the arena's diagonal, the agent relays
  // what it hears (docs/allocation.md, Partial connectivity).
  double radio_range{std::numeric_limits<double>::infinity()};
  // The team's ids by position, shared by the agents of one process: every robot looks up the
  // sender of every message, and one table stays in cache where one per agent did not. Null, or
  // not the team's: the agent builds its own.
  std::shared_ptr<const IdIndex> team_index;
  // The run's seed: with the robot's id it seeds the agent's own random draws (retry jitter),
  // so a run with a given seed negotiates the same way in every process that hosts agents.
  std::uint64_t seed{0};
};

struct Outgoing {
  std::string to;  // "" = broadcast
  protocol::Message message;
};

// One round's messages. They are shared, not owned: the runner decodes a broadcast once for
// all its receivers (and keeps it alive for the round), and resolves its ids once for them.
using Inbox = std::vector<Delivery>;

struct Outbox {
  std::vector<Outgoing> messages;
  std::vector<Event> events;
  std::vector<double> decision_us;  // wall-clock µs of each selection decision (not deterministic)
};

class Context;
class Negotiator;
class Membership;
class IdleMotion;

// The thin agent: it routes each message to the part that handles it and ticks the parts; the
// Negotiator holds the auctions, the Membership liveness and the coalition, the IdleMotion what
// a robot holding nothing does with its body, the Context what they share (framework/src/agent,
// docs/allocation.md).
class DEMIR_API Agent {
 public:
  explicit Agent(AgentSetup setup);
  ~Agent();
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  RobotCommand step(double now, double dt, const RobotState& state, Outbox& out);
  void receive(double now, const Inbox& inbox, Outbox& out);
  void receive(double now, const std::vector<protocol::Message>& inbox, Outbox& out);  // owned copies
  void quiet(double now, Outbox& out);

  [[nodiscard]] const std::string& id() const;
  [[nodiscard]] bool busy() const;
  [[nodiscard]] bool wants_step() const;
  [[nodiscard]] std::string current_task() const;
  [[nodiscard]] bool executing() const;
  [[nodiscard]] const Beliefs& beliefs() const;
  [[nodiscard]] std::size_t open_auctions() const;

 private:
  void handle(const protocol::Message& m, const MessageIds& ids, Outbox& out);
  // A relayed message: passed on (Relayer) and, when for us, handled as if heard from its sender.
  // `last_hop`: the robot whose copy brought it.
  void unwrap(const protocol::Relay& relay, int last_hop, Outbox& out);
  // Whether a copy from here may reach a robot that the copy from `last_hop` did not (or the
  // addressee `to`, when one is named): by the positions last heard.
  [[nodiscard]] bool relay_helps(int last_hop, int to) const;
  void decide(Outbox& out);  // runs the selection policy when beliefs changed

  std::unique_ptr<Context> c_;
  std::unique_ptr<Negotiator> negotiator_;
  std::unique_ptr<Membership> membership_;
  std::unique_ptr<IdleMotion> idle_;
  // Reused for every message: a delivery's ids when it brings none of this team and mission, and
  // a relayed message's.
  MessageIds own_ids_, relay_ids_;
};

}  // namespace demir::agent
