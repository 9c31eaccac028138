#pragma once
// Contract-Net negotiation (Sec. IV-C) and the conflict rules of Sec. IV-D: this robot's own
// auctions, the auctions it hears and bids in, the awards it takes or declines.
//
// Each own auction is a small state machine (docs/allocation.md, The agent's parts):
//   open      announced, collecting bids until its deadline (0: the quiet round); repeated
//             each heartbeat while its bids cannot fill the slots
//   awarding  its coalition chosen and awarded; a decline is refilled from the other bids
//   formed    every member accepted: the auction ends, the coalition holds the task
//   cancelled it could not fill its slots, lost a same-task conflict, or its task ended
// (formed and cancelled remove it). docs/allocation.md gives every rule.
#include "context.hpp"

#include <demir/protocol/message.hpp>
#include <demir/selection/selection_policy.hpp>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace demir::agent {

class Membership;

class Negotiator {
 public:
  explicit Negotiator(Context& c);
  void set_membership(Membership& m) { membership_ = &m; }

  // messages
  void rank_announces(const Inbox& inbox);  // before a round: the best announce per task in it
  void on_announce(const std::string& from, double sent, const protocol::Announce& a, const MessageIds& ids, Outbox& out);
  void on_bid(const std::string& from, const protocol::Bid& b, Outbox& out);
  void on_join_request(const std::string& from, const protocol::Bid& b, Outbox& out);  // a Bid with auction 0
  void on_award(const std::string& from, const protocol::Award& a, const MessageIds& ids, Outbox& out);
  void on_reply(const std::string& from, const protocol::Reply& r, Outbox& out);
  void on_cancel(const std::string& from, const protocol::Cancel& c, Outbox& out);
  void resolve_awards(Outbox& out);  // after a round: the awards it brought, taken or declined

  // ticks
  void close_due(Outbox& out);    // auctions whose deadline has come
  void close_quiet(Outbox& out);  // a quiet round: deadline-0 auctions, then a deferred announce
  [[nodiscard]] bool deferred_overdue() const;  // a deferred announce whose quiet round never came
  // At a heartbeat: auctions heard long ago are forgotten; unanswered awards and unfilled
  // announces are repeated; a task staged for robots that never came is given up.
  void forget_stale();
  void retransmit(Outbox& out);
  void give_up_staging(Outbox& out);
  // Acts on the selection's decision (DPTSS): join a coalition, auction a task, switch to it.
  void act(const selection::Decision& d, Outbox& out);

  // what the other parts ask or tell
  [[nodiscard]] bool bound() const { return !auctions_.empty(); }  // an auctioneer is bound to its own intention
  [[nodiscard]] std::size_t open_auctions() const { return auctions_.size(); }
  [[nodiscard]] bool recruiting(int task) const;
  void open_auction(int task, std::vector<std::string> keep, Outbox& out);
  // Our fresh auction (not awarded, not a re-recruit) for the task, if any, gives way.
  void withdraw_fresh(int task, const std::string& reason, Outbox& out);
  void drop_task(int task);  // forget any commitment or own auction for it, silently
  // `who` was presumed failed: its auctions are forgotten, its bids void, an award it never
  // answered declined.
  void presumed_failed(const std::string& who, Outbox& out);

 private:
  enum class Phase { open, awarding };  // formed and cancelled auctions are gone
  struct OwnAuction {
    std::uint64_t id{0};
    int task{-1};
    int reqno{1};
    double own_cost{0.0};
    double deadline{0.0};  // absolute s; 0 = when the round is quiet
    std::vector<std::string> keep;  // coalition kept when re-recruiting
    std::map<std::string, protocol::Bid> bids;
    Phase phase{Phase::open};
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
  void join(int task, Outbox& out);  // act on a `join` decision (Algorithm 3)
  [[nodiscard]] bool defers_announce(int task) const;  // a lower-id free robot would announce it
  void announce_deferred(Outbox& out);
  // Partial connectivity: an auction of a task the robots this one hears cannot staff leaves it
  // holding the task alone, on its way to it, recruiting (docs/allocation.md).
  [[nodiscard]] bool stage(OwnAuction& a, Outbox& out);
  [[nodiscard]] double award_cost(const OwnAuction& a) const;  // the highest cost among its members

  Context& c_;
  Membership* membership_{nullptr};
  std::map<std::uint64_t, OwnAuction> auctions_;
  std::map<std::pair<std::string, std::uint64_t>, HeardAuction> heard_;
  std::vector<std::pair<std::string, protocol::Award>> pending_awards_;
  // Own auctions withdrawn after a same-task conflict: a late bid in one gets a Cancel back
  // (its bidder did not hear the winner's announce). Ids only grow: a bounded window.
  std::set<std::uint64_t> withdrawn_;
  // The best announce per task in the inbox being handled (task → auctioneer, auction): a bid in
  // any other announce of that task would be wasted.
  std::map<std::string, std::pair<std::string, std::uint64_t>, std::less<>> round_best_;
  // task → (auctioneer, auction) of the last Award heard for it: a Cancel of that auction voids
  // the coalition it announced, even when the auctioneer is not a member (issue 4).
  std::map<int, std::pair<std::string, std::uint64_t>> award_of_;
  std::map<int, double> join_asked_;  // task → earliest time to send it another join request
  // Announcement storms (docs/allocation.md, Auctions): a fresh announce deferred to a
  // lower-id free robot, made in the quiet round if nobody announced the task by then.
  bool defer_announce_{false};  // agent.defer_announce
  int deferred_{-1};
  double deferred_at_{0.0};
};

}  // namespace demir::agent
