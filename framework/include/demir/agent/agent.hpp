#pragma once
// One robot's agent (Sec. IV-C, IV-D): beliefs, selection policy, Contract-Net negotiator,
// executor and precaution routines. It sees the world only through its own RobotState and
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

  [[nodiscard]] const std::string& id() const { return setup_.spec.id; }
  [[nodiscard]] bool busy() const { return cur_.has_value(); }
  [[nodiscard]] bool wants_step() const { return cur_ && cur_->exec && !cur_->exec->begun(); }
  [[nodiscard]] std::string current_task() const;
  [[nodiscard]] bool executing() const { return cur_ && cur_->started; }
  [[nodiscard]] const Beliefs& beliefs() const { return beliefs_; }
  [[nodiscard]] std::size_t open_auctions() const { return auctions_.size(); }

 private:
  class Costs;
  struct Commitment {
    int task{-1};
    std::string auctioneer;  // who awarded it
    std::uint64_t auction{0};
    std::string leader;      // the auctioneer if a member, else the lowest member id
    std::vector<std::string> members;  // sorted
    double cost{0.0};
    bool started{false};     // the coalition was in place: the leader said Start
    bool in_place{false};    // this robot stands where the task begins
    bool ready_sent{false};
    bool done_sent{false};   // this member's share is done and the leader was told
    double started_at{0.0};
    double since{0.0};  // s, when this robot committed
    // s, when its auction formed here (every member accepted); +inf: not this robot's auction
    double formed_at{std::numeric_limits<double>::infinity()};
    // s; finite: held alone for members it could not hear (stage()), given up at this time
    double staged_until{std::numeric_limits<double>::infinity()};
    std::set<std::string> ready;  // leader: members in place
    std::set<std::string> done;   // leader: members whose share of the started task is done
    std::unique_ptr<Executor> exec;
  };
  struct OwnAuction {
    std::uint64_t id{0};
    int task{-1};
    int reqno{1};
    double own_cost{0.0};
    double deadline{0.0};  // absolute s; 0 = when the round is quiet
    std::vector<std::string> keep;  // coalition kept when re-recruiting
    std::map<std::string, protocol::Bid> bids;
    bool awarding{false};
    std::vector<std::string> members;  // awarded
    std::set<std::string> accepted, declined;
  };
  struct HeardAuction {
    protocol::Announce announce;
    int task{-1};  // announce.task's index (decisions scan every auction heard)
    std::string auctioneer;
    bool bid{false};
    double heard_at{0.0};  // s; forgotten after failure_timeout (its award or cancel was lost)
  };

  // messages
  void send(const std::string& to, protocol::Body body, Outbox& out);
  void emit(Event e, Outbox& out);
  void handle(const protocol::Message& m, const MessageIds& ids, Outbox& out);
  // Robot r proves alive at `at` (s): directly heard now, or sent at `at` and relayed.
  void heard(int r, double at, std::uint64_t cast, bool direct);
  // A relayed message: passed on (Relayer) and, when for us, handled as if heard from its sender.
  // `last_hop`: the robot whose copy brought it.
  void unwrap(const protocol::Relay& relay, int last_hop, Outbox& out);
  // Whether a copy from here may reach a robot that the copy from `last_hop` did not (or the
  // addressee `to`, when one is named): by the positions last heard.
  [[nodiscard]] bool relay_helps(int last_hop, int to) const;
  void on_announce(const std::string& from, double sent, const protocol::Announce& a, const MessageIds& ids, Outbox& out);
  void on_bid(const std::string& from, const protocol::Bid& b, Outbox& out);
  void on_join_request(const std::string& from, const protocol::Bid& b, Outbox& out);  // a Bid with auction 0
  void on_award(const std::string& from, const protocol::Award& a, const MessageIds& ids, Outbox& out);
  void on_reply(const std::string& from, const protocol::Reply& r, Outbox& out);
  void on_cancel(const std::string& from, const protocol::Cancel& c, Outbox& out);
  void on_ready(const std::string& from, const protocol::Ready& r, Outbox& out);
  void on_start(const std::string& from, const protocol::Start& s, const MessageIds& ids);
  void on_achieved(int task);  // learned achieved (an Achieved, or a successor's announce)
  void on_stop(const std::string& from, const protocol::Stop& s);
  void on_failed(const std::string& from, const protocol::Failed& f);
  void on_reqno(const std::string& from, const protocol::ReqnoChange& r, Outbox& out);
  void on_yield(const std::string& from, const protocol::Yield& y, Outbox& out);
  void on_status(const std::string& from, double sent, const protocol::Status& s, const MessageIds& ids, Outbox& out);
  void resolve_awards(Outbox& out);

  // negotiation
  void decide(Outbox& out);
  void open_auction(int task, std::vector<std::string> keep, Outbox& out);
  void close_auction(std::uint64_t id, Outbox& out);
  void cancel_auction(std::uint64_t id, const std::string& reason, Outbox& out, bool bidders_only = false);
  // A fresh auction, not yet awarded, that lost a same-task conflict: cancelled like any other,
  // but the Cancel goes only to its bidders (docs/allocation.md, Same-task conflicts).
  void withdraw_auction(std::uint64_t id, const std::string& reason, Outbox& out);
  void award(OwnAuction& a, Outbox& out);
  void formed(std::uint64_t id, Outbox& out);
  // `again`: the auctioneer repeated its announce, so a bid already sent is sent once more.
  void maybe_bid(const std::string& auctioneer, HeardAuction& h, Outbox& out, bool again = false);
  [[nodiscard]] std::vector<std::string> candidates(const OwnAuction& a) const;  // ranked for fill()
  void repeat_announces(Outbox& out);
  void bid_in_best(int task, Outbox& out);  // the best open heard auction for the task
  void forget_outranked(const std::string& auctioneer, std::uint64_t auction);
  void rank_announces(const Inbox& inbox);  // fills round_best_
  void join(int task, Outbox& out);  // act on a `join` decision (Algorithm 3)
  [[nodiscard]] bool defers_announce(int task) const;  // a lower-id free robot would announce it
  void announce_deferred(Outbox& out);
  void commit(int task, const std::string& auctioneer, std::uint64_t auction, std::vector<std::string> members,
              double cost, bool as_next);
  void maybe_start(Outbox& out);
  void maybe_achieve(Outbox& out);  // leader: every member's share is done
  void take_leader(Commitment& c, const std::string& leader, Outbox& out);  // the coalition's leader changed
  void recruit(const std::string& reason, Outbox& out);
  void finish_current(Outbox& out);

  // precaution
  void heartbeat(Outbox& out);
  [[nodiscard]] double keepalive_period() const;  // s between broadcasts at the most
  void forget_abandoned();
  // Where this robot is and what it holds now: a Status without the achieved list.
  [[nodiscard]] protocol::Status own_status() const;
  void check_timeouts(Outbox& out);
  void lost_member(const std::string& robot, Outbox& out);
  void note_commitment();  // a Status is due when the commitment changed (delta statuses)
  void drop_task(int task);  // forget any commitment or own auction for it, silently
  // Forgets the commitments (current, queued) `which` matches, in the beliefs too, and begins
  // the queued one when the current one went.
  template <class Which>
  void drop_commitments(Which which);

  // helpers
  [[nodiscard]] bool suitable(int robot, int task) const;  // by robot index
  [[nodiscard]] bool fits(const std::vector<std::string>& caps, const std::vector<std::string>& slot_caps,
                          int task) const;
  // The same for robot index r, by capability mask (slot_mask = mask_of(slot_caps)).
  [[nodiscard]] bool fits(int r, const std::vector<std::string>& slot_caps, std::uint64_t slot_mask, int task) const;
  [[nodiscard]] std::uint64_t mask_of(const std::vector<std::string>& caps) const;  // the bits of those named
  [[nodiscard]] std::vector<Slot> slots(int task) const;  // with run-time reqno applied
  [[nodiscard]] std::optional<std::vector<std::string>> fill(int task, const std::vector<std::string>& keep,
                                                             const std::vector<std::string>& ranked) const;
  // The same by robot index (-1 = not of the team): the check of every robot per decision.
  [[nodiscard]] std::optional<std::vector<int>> fill(int task, const std::vector<int>& keep, const std::vector<int>& ranked) const;
  [[nodiscard]] bool staffable_now(int task) const;
  [[nodiscard]] double cost_from(int task, const Pose2& from) const;
  // Timing (docs/allocation.md): how long a message and its answer may take over this radio, and
  // how long an auction stays open (0: until the round is quiet).
  [[nodiscard]] double round_trip() const;
  // s, the longest a message may take to reach any robot: the transport's delay, once per hop
  // when relaying.
  [[nodiscard]] double path_delay() const;
  // Partial connectivity: the task needs robots this one cannot hear now (presumed failed);
  // an auction of it that could not fill its slots leaves this robot holding it alone, on its
  // way to the task, recruiting (docs/allocation.md, Partial connectivity).
  [[nodiscard]] bool needs_unheard(int task) const;
  [[nodiscard]] bool stage(OwnAuction& a, Outbox& out);
  void give_up_staging(Outbox& out);
  [[nodiscard]] double auction_window() const;
  [[nodiscard]] double my_cost(int task) const;  // idle: from here; busy: after the current task
  [[nodiscard]] double remaining(const Commitment& c) const;
  [[nodiscard]] Pose2 final_pose(const Commitment& c) const;
  [[nodiscard]] static std::string leader_of(const std::string& auctioneer, const std::vector<std::string>& members);
  [[nodiscard]] const Task& task(int index) const { return setup_.mission->tasks()[static_cast<std::size_t>(index)]; }
  [[nodiscard]] Commitment* commitment(int task);

  AgentSetup setup_;
  std::unique_ptr<Costs> costs_;
  BeliefView view_;
  Beliefs beliefs_;
  double now_{0.0};
  double dt_{0.0};  // the last step's
  RobotState state_;
  std::uint64_t seq_{0};
  std::uint64_t cast_{0};  // broadcasts sent (Message::cast)
  Relayer relayer_;
  MessageIds relay_ids_;  // a relayed message's ids
  FailureDetector detector_;
  double next_heartbeat_{0.0};
  double silent_since_{-1e300};  // the earliest last-heard time of a robot alive at the last scan
  bool dirty_{true};  // beliefs changed since the last decision
  std::optional<Commitment> cur_, next_;
  std::map<std::uint64_t, OwnAuction> auctions_;
  std::map<std::pair<std::string, std::uint64_t>, HeardAuction> heard_;
  std::vector<std::pair<std::string, protocol::Award>> pending_awards_;
  // Auctions whose Award this robot declined or whose commitment it dropped, (auctioneer,
  // auction) → when it last did: their auctioneers have replaced it and never take it back, so a
  // retransmission of the Award sent before the decline arrived is declined again
  // (docs/protocol.md, Findings 1). Kept for
  // failure_timeout after the last decline, longer than a retransmission can be in flight.
  std::map<std::pair<std::string, std::uint64_t>, double> declined_;
  std::map<int, double> retry_after_;  // task → earliest time to auction it again
  // How long to wait before auctioning a task again after an auction of it found no coalition:
  // a heartbeat on average, drawn from [0.5, 1.5) periods, so that robots whose auctions failed
  // at the same instant (each bound to its own, none bidding in the other's) do not try again
  // in the same instant forever (docs/allocation.md, Livelock).
  [[nodiscard]] double retry_delay();
  std::mt19937_64 rng_;
  // Backing off (docs/allocation.md, Livelock): a task whose execution failed here is neither
  // selected, bid for nor joined by this robot until `until`; each failure doubles the wait.
  struct Backoff {
    int failures{0};
    double until{0.0};
  };
  std::map<int, Backoff> backoff_;  // by task index
  double backoff_wake_{std::numeric_limits<double>::infinity()};  // the earliest `until` still ahead
  void back_off(int task);
  [[nodiscard]] bool backing_off(int task) const;
  // Backing off, or its type says this robot cannot take it up as it stands (TaskType::can_begin).
  [[nodiscard]] bool barred_now(int task) const;
  // Delta statuses (docs/allocation.md, Heartbeat): what the last Status said, whether a new
  // one is due, and when this robot last broadcast anything (any broadcast proves it alive).
  struct StatusKey {
    int task{-1};
    bool started{false};
    int reqno{0};
    std::vector<std::string> members;
  };
  // Announcement storms (docs/allocation.md, Auctions): a fresh announce deferred to a
  // lower-id free robot, made in the quiet round if nobody announced the task by then.
  bool defer_announce_{false};  // agent.defer_announce
  bool periodic_status_{false};  // agent.statuses: periodic (a Status every heartbeat)
  int deferred_{-1};
  double deferred_at_{0.0};
  StatusKey status_key_;
  bool status_due_{true};  // the first heartbeat says where everyone stands
  double last_broadcast_{0.0};
  // The achieved list in statuses (heartbeat): how much of the learned order the last status
  // reached, and when one last carried all of it (-inf: the next one must).
  std::size_t achieved_sent_{0};
  double achieved_whole_at_{0.0};
  // task → (auctioneer, auction) of the last Award heard for it: a Cancel of that auction voids
  // the coalition it announced, even when the auctioneer is not a member (issue 4).
  std::map<int, std::pair<std::string, std::uint64_t>> award_of_;
  std::map<int, double> join_asked_;  // task → earliest time to send it another join request
  // Tasks this robot auctioned, led a coalition of, or declined to lead: a Ready for one it no longer leads is
  // from a member left behind (its Cancel or Stop was lost), answered with a Stop.
  std::set<int> led_;
  // Own auctions withdrawn after a same-task conflict: a late bid in one gets a Cancel back
  // (its bidder did not hear the winner's announce). Ids only grow: a bounded window.
  std::set<std::uint64_t> withdrawn_;
  MessageIds own_ids_;  // a delivery's ids when it brings none of this team and mission
  // The best announce per task in the inbox being handled (task → auctioneer, auction): a bid in
  // any other announce of that task would be wasted.
  std::map<std::string, std::pair<std::string, std::uint64_t>, std::less<>> round_best_;
  // By task index: its type's required capabilities, sorted (empty optional: no such type
  // loaded). fits() asked the plugin and sorted its answer for every robot it checked.
  std::vector<std::optional<std::vector<std::string>>> required_;
  // By task index: its type and cost function as loaded (null: none), found once instead of by
  // name at every cost the selection asks for.
  std::vector<const TaskType*> type_of_;
  std::vector<const CostFunction*> cost_function_of_;
  // cost_from()'s last answer per task. A cost is a function of the task, the robot, the pose it
  // is reached from and the objects the robot believes in (view_.version()); the selection asks
  // for every eligible task at every decision, mostly from the same pose.
  struct CostMemo {
    Pose2 from;
    std::uint64_t view{0};
    double cost{0.0};
    bool valid{false};
  };
  mutable std::vector<CostMemo> cost_memo_;
  // The mission's capabilities as bits (at most 64, else `masks` is off and fits() compares
  // names): each robot's (by index), each task's required ones and each task's slots' (by task
  // index, in the mission's slot order; a run-time reqno changes counts, not capabilities).
  struct CapabilityMasks {
    std::map<std::string, int> bit;
    bool masks{true};
    std::vector<std::uint64_t> robot, required;
    std::vector<std::vector<std::uint64_t>> slots;
  } caps_;
};

}  // namespace demir::agent
