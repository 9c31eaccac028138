#pragma once
// What the parts of one robot's agent share (the Negotiator, the Membership, the IdleMotion and
// the Agent that routes messages and ticks): its setup and beliefs, its clock and body, its radio
// link (sending, relaying, the failure detector and the timing derived from the radio), its
// commitments, its costs with their back-off, and which robots fit which slots. Each part owns
// what only it uses. docs/allocation.md gives every rule.
#include "commitment.hpp"
#include "slot_fit.hpp"

#include <demir/agent/agent.hpp>
#include <demir/agent/belief_view.hpp>
#include <demir/agent/beliefs.hpp>
#include <demir/agent/failure_detector.hpp>
#include <demir/agent/message_ids.hpp>
#include <demir/agent/relayer.hpp>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace demir::agent {

class Context {
 public:
  explicit Context(AgentSetup setup);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  [[nodiscard]] const std::string& id() const { return setup.spec.id; }
  [[nodiscard]] const Task& task(int index) const { return setup.mission->tasks()[static_cast<std::size_t>(index)]; }

  AgentSetup setup;
  // By task index: its type and cost function as loaded (null: none), found once instead of by
  // name at every cost the selection asks for.
  std::vector<const TaskType*> type_of;
  std::vector<const CostFunction*> cost_function_of;

 private:
  class Oracle;  // the selection's costs, from this context
  std::unique_ptr<Oracle> oracle_;

 public:
  BeliefView view;
  Beliefs beliefs;
  SlotFit fit;
  double now{0.0};
  double dt{0.0};  // the last step's
  RobotState state;
  bool dirty{true};  // beliefs changed since the last decision
  // Weighing a switch: the selection's cost of another task is from here, dropping the current.
  void set_switching(bool on);

  // ---- the radio link
  Relayer relayer;
  FailureDetector detector;
  std::uint64_t seq{0};
  std::uint64_t cast{0};  // broadcasts sent (Message::cast)
  double last_broadcast{0.0};
  // `to` "" = broadcast; a unicast to a robot not heard directly of late goes out relayed.
  void send(const std::string& to, protocol::Body body, Outbox& out);
  void emit(Event e, Outbox& out);
  // Timing (docs/allocation.md): how long a message and its answer may take over this radio.
  [[nodiscard]] double round_trip() const;
  // s, the longest a message may take to reach any robot: the transport's delay, once per hop
  // when relaying.
  [[nodiscard]] double path_delay() const;
  // s, how long an auction stays open (0: until the round is quiet).
  [[nodiscard]] double auction_window() const;
  [[nodiscard]] double keepalive_period() const;  // s between broadcasts at the most

  // ---- commitments
  std::optional<Commitment> cur, next;
  [[nodiscard]] Commitment* commitment(int task);
  void commit(int task, const std::string& auctioneer, std::uint64_t auction, std::vector<std::string> members,
              double cost, bool as_next);
  // Forgets the commitments (current, queued) `which` matches, in the beliefs too, and begins
  // the queued one when the current one went.
  template <class Which>
  void drop_commitments(Which which);
  void finish_current();
  // Auctions whose Award this robot declined or whose commitment it dropped, (auctioneer,
  // auction) → when it last did: their auctioneers have replaced it and never take it back, so a
  // retransmission of the Award sent before the decline arrived is declined again
  // (docs/protocol.md, Findings 1). Kept for failure_timeout after the last decline, longer than
  // a retransmission can be in flight.
  std::map<std::pair<std::string, std::uint64_t>, double> declined;
  // Tasks this robot auctioned, led a coalition of, or declined to lead: a Ready for one it no
  // longer leads is from a member left behind (its Cancel or Stop was lost), answered with a Stop.
  std::set<int> led;
  std::map<int, double> retry_after;  // task → earliest time to auction it again
  // How long to wait before auctioning a task again after an auction of it found no coalition:
  // a heartbeat on average, drawn from [0.5, 1.5) periods, so that robots whose auctions failed
  // at the same instant (each bound to its own, none bidding in the other's) do not try again
  // in the same instant forever (docs/allocation.md, Livelock).
  [[nodiscard]] double retry_delay();

  // ---- costs and back-off
  [[nodiscard]] double cost_from(int task, const Pose2& from) const;
  [[nodiscard]] double my_cost(int task) const;  // idle: from here; busy: after the current task
  [[nodiscard]] bool affordable(int task) const;  // its reqcs within the capacity left
  [[nodiscard]] double remaining(const Commitment& c) const;
  [[nodiscard]] Pose2 final_pose(const Commitment& c) const;
  // Backing off (docs/allocation.md, Livelock): a task whose execution failed here is neither
  // selected, bid for nor joined by this robot until `until`; each failure doubles the wait.
  void back_off(int task);
  [[nodiscard]] bool backing_off(int task) const;
  // Backing off, or its type says this robot cannot take it up as it stands (TaskType::can_begin).
  [[nodiscard]] bool barred_now(int task) const;
  // A back-off ended at `now`: the task may be selected again (the selection must look).
  void wake_from_backoff();

 private:
  std::mt19937_64 rng_;
  struct Backoff {
    int failures{0};
    double until{0.0};
  };
  std::map<int, Backoff> backoff_;  // by task index
  double backoff_wake_{std::numeric_limits<double>::infinity()};  // the earliest `until` still ahead
  // cost_from()'s last answer per task. A cost is a function of the task, the robot, the pose it
  // is reached from and the objects the robot believes in (view.version()); the selection asks
  // for every eligible task at every decision, mostly from the same pose.
  struct CostMemo {
    Pose2 from;
    std::uint64_t view{0};
    double cost{0.0};
    bool valid{false};
  };
  mutable std::vector<CostMemo> cost_memo_;
};

template <class Which>
void Context::drop_commitments(Which which) {
  for (auto* slot : {&cur, &next})
    if (*slot && which(**slot)) {
      // Done with that auction: a copy of its Award still in flight (a retransmission, a
      // duplicate) is declined, not taken for a new one (a robot that lost a duplicate-execution
      // conflict took the task up again at each copy and went on after it was achieved).
      if ((*slot)->auctioneer != id()) declined[{(*slot)->auctioneer, (*slot)->auction}] = now;
      if (slot == &cur) beliefs.set_commitment(beliefs.snapshot().self, -1);
      slot->reset();
    }
  if (!cur && next) {
    cur = std::move(next);
    next.reset();
    beliefs.set_commitment(beliefs.snapshot().self, cur->task);
  }
}

}  // namespace demir::agent
