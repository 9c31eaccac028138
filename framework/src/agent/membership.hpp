#pragma once
// Membership and precaution (Sec. IV-C, after DEMiR-CF): who is alive (heard, presumed failed
// after silence, readmitted), what this robot tells the team (heartbeats carrying its status and
// what it knows achieved), and the coalition it is in: executing its share, starting and
// achieving it as leader, regathering when a member is lost or reqno grows, taking over when the
// leader is lost, and resolving two coalitions of one task. docs/allocation.md gives every rule.
#include "context.hpp"

#include <demir/protocol/message.hpp>

#include <string>
#include <vector>

namespace demir::agent {

class Negotiator;

class Membership {
 public:
  explicit Membership(Context& c);
  void set_negotiator(Negotiator& n) { negotiator_ = &n; }

  // ticks
  void check_timeouts(Outbox& out);  // presumes silent robots failed
  void heartbeat_if_due(Outbox& out);
  // Steps the current commitment's execution; what it reports (failed, more robots needed, in
  // place, share done) goes to the coalition. Returns the command for the next world step.
  RobotCommand execute(const RobotState& state, double dt, Outbox& out);
  void note_commitment();  // after a round: a Status is due when the commitment changed

  // Robot r proves alive at `at` (s): directly heard now, or sent at `at` and relayed.
  void heard(int r, double at, std::uint64_t cast, bool direct);

  // messages
  void on_ready(const std::string& from, const protocol::Ready& r, Outbox& out);
  void on_start(const std::string& from, const protocol::Start& s, const MessageIds& ids);
  void on_achieved(int task);  // learned achieved (an Achieved, or a successor's announce)
  void on_stop(const std::string& from, const protocol::Stop& s);
  void on_failed(const std::string& from, const protocol::Failed& f);
  void on_reqno(const std::string& from, const protocol::ReqnoChange& r, Outbox& out);
  void on_yield(const std::string& from, const protocol::Yield& y, Outbox& out);
  void on_status(const std::string& from, double sent, const protocol::Status& s, const MessageIds& ids, Outbox& out);

  // the coalition, as its leader
  void maybe_start(Outbox& out);
  void take_leader(Commitment& c, const std::string& leader, Outbox& out);  // the coalition's leader changed
  void recruit(const std::string& reason, Outbox& out);
  // Where this robot is and what it holds now: a Status without the achieved list.
  [[nodiscard]] protocol::Status own_status() const;

 private:
  void heartbeat(Outbox& out);
  void forget_abandoned();
  void lost_member(const std::string& robot, Outbox& out);
  // Our leader (robot index) says, in a status sent at `sent`, that it holds task `task` (-1:
  // none) with `members` robots: it left our coalition.
  [[nodiscard]] bool leader_left(int leader, double sent, int task, std::size_t members) const;
  void maybe_achieve(Outbox& out);  // leader: every member's share is done

  Context& c_;
  Negotiator* negotiator_{nullptr};
  double next_heartbeat_{0.0};
  double silent_since_{-1e300};  // the earliest last-heard time of a robot alive at the last scan
  // Delta statuses (docs/allocation.md, Heartbeat): what the last Status said and whether a new
  // one is due.
  struct StatusKey {
    int task{-1};
    bool started{false};
    int reqno{0};
    std::vector<std::string> members;
  };
  bool periodic_status_{false};  // agent.statuses: periodic (a Status every heartbeat)
  StatusKey status_key_;
  bool status_due_{true};  // the first heartbeat says where everyone stands
  // The achieved list in statuses (heartbeat): how much of the learned order the last status
  // reached, and when one last carried all of it (-inf: the next one must).
  std::size_t achieved_sent_{0};
  double achieved_whole_at_{0.0};
};

}  // namespace demir::agent
