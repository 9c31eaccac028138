// Contract-Net negotiation (Sec. IV-C): announce, bid, award, accept/decline, and the conflict
// rules of Sec. IV-D. docs/allocation.md explains each rule.
#include "negotiator.hpp"

#include "membership.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demir::agent {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
// Same-task conflicts: an auction that re-recruits for a coalition that exists beats a fresh
// one; then the lower cost; then the lower auctioneer id.
struct Rank {
  bool re_recruit;
  double cost;
  const std::string& auctioneer;
};
Rank rank(const protocol::Announce& a, const std::string& auctioneer) {
  return {!a.members.empty(), a.cost, auctioneer};
}
bool better(const Rank& a, const Rank& b) {
  if (a.re_recruit != b.re_recruit) return a.re_recruit;
  if (a.cost != b.cost) return a.cost < b.cost;
  return a.auctioneer < b.auctioneer;
}
// A leader left alone in a coalition that needs more (its members were lost and its re-recruit
// found nobody), not staged: nobody waits on it, so it is as free as an idle robot. Queued
// behind that task instead, an award waited for good when the robots the task needs were the
// ones waiting for it (campaign seed 1, run1468, run2619, run8363).
template <class C>
bool alone_short(const C& c, const std::string& self, int reqno) {
  return c.leader == self && c.members.size() == 1 && !c.started && reqno > 1 && !std::isfinite(c.staged_until);
}
}  // namespace

Negotiator::Negotiator(Context& c) : c_(c), defer_announce_(c.setup.config.defer_announce) {}

void Negotiator::close_due(Outbox& out) {
  for (auto it = auctions_.begin(); it != auctions_.end();) {
    const auto id = it++->first;
    const auto& a = auctions_.at(id);
    if (a.phase == Phase::open && a.deadline > 0 && c_.now >= a.deadline) close_auction(id, out);
  }
}

void Negotiator::close_quiet(Outbox& out) {
  std::vector<std::uint64_t> due;
  for (const auto& [id, a] : auctions_)
    if (a.phase == Phase::open && a.deadline <= 0) due.push_back(id);
  for (auto id : due) close_auction(id, out);
  announce_deferred(out);  // after closing: its own new auction waits for its bids
}

bool Negotiator::deferred_overdue() const { return deferred_ >= 0 && deferred_at_ < c_.now; }

bool Negotiator::recruiting(int t) const {
  for (const auto& [aid, a] : auctions_)
    if (a.task == t) return true;
  return false;
}

void Negotiator::withdraw_fresh(int t, const std::string& reason, Outbox& out) {
  for (auto& [aid, mine] : auctions_)
    if (mine.task == t && mine.keep.empty() && mine.phase == Phase::open) {
      withdraw_auction(aid, reason, out);
      return;
    }
}

// An auction heard long ago whose end never reached us (lost, or a withdrawn loser that told
// only its bidders) is forgotten; its task may be auctioned again, so decide again. Not before
// its deadline and a round trip: an announce that can fill its slots is not repeated, and a
// window longer than failure_timeout (a lossy radio's repeats, relays' hops) outlasted it. The
// bidder then forgot its bid, opened an auction of its own and declined the Award it had bid
// for, and two auctioneers that each needed the other did so in turns (campaign seed 1,
// run6585: 23 % loss, a 14 s window, t1 and t3 cancelled in turns for 100 s).
void Negotiator::forget_stale() {
  if (std::erase_if(heard_, [&](const auto& kv) {
        return c_.now - kv.second.heard_at > c_.setup.config.failure_timeout &&
               c_.now > kv.second.announce.deadline + c_.round_trip();
      }))
    c_.dirty = true;
}

// Awards not yet answered, and announces still short of bids. Receivers treat repeats
// idempotently, so a lost message costs one heartbeat period.
void Negotiator::retransmit(Outbox& out) {
  for (auto& [aid, a] : auctions_)
    if (a.phase == Phase::awarding) c_.send("", protocol::Award{c_.task(a.task).id, aid, a.members, award_cost(a), a.reqno}, out);
  repeat_announces(out);
}

void Negotiator::presumed_failed(const std::string& who, Outbox& out) {
  for (auto it = heard_.begin(); it != heard_.end();)
    it = it->second.auctioneer == who ? heard_.erase(it) : std::next(it);
  // Its bids are void; an award it never answered counts as declined. A member kept by our
  // re-recruit is kept no more, and its acceptance is void (it never comes to the task): a
  // re-recruit opened for one lost member still kept another lost in the same check, so the
  // coalition formed with the dead robot in it and waited on it for good (campaign seed 1, run9882).
  std::vector<std::uint64_t> unanswered;
  for (auto& [aid, a] : auctions_) {
    a.bids.erase(who);
    std::erase(a.keep, who);
    if (a.phase == Phase::awarding && contains(a.members, who)) a.accepted.erase(who), unanswered.push_back(aid);
  }
  for (auto aid : unanswered)
    on_reply(who, protocol::Reply{c_.task(auctions_.at(aid).task).id, aid, c_.id(), false, "presumed failed"}, out);
}

void Negotiator::open_auction(int t, std::vector<std::string> keep, Outbox& out) {
  OwnAuction a;
  a.id = c_.seq + 1;  // the announce's own sequence number: unique per auctioneer
  a.task = t;
  a.reqno = c_.beliefs.task(t).reqno;
  a.own_cost = keep.empty() ? c_.my_cost(t) : c_.cost_from(t, c_.state.pose);
  const double window = c_.auction_window();
  a.deadline = window > 0 ? c_.now + window : 0.0;
  a.keep = std::move(keep);
  c_.led.insert(t);
  c_.emit({.type = "auction_opened", .task = c_.task(t).id, .robots = {c_.id()}, .cost = a.own_cost, .reqno = a.reqno}, out);
  c_.send("", protocol::Announce{c_.task(t).id, a.id, a.reqno, a.own_cost, a.keep, a.deadline}, out);
  auctions_[a.id] = std::move(a);
}

void Negotiator::withdraw_auction(std::uint64_t aid, const std::string& reason, Outbox& out) {
  const auto it = auctions_.find(aid);
  if (it == auctions_.end()) return;
  // Awarded or re-recruiting auctions live in others' beliefs: only a broadcast undoes them.
  cancel_auction(aid, reason, out, it->second.phase == Phase::open && it->second.keep.empty());
}

void Negotiator::cancel_auction(std::uint64_t aid, const std::string& reason, Outbox& out, bool bidders_only) {
  const auto it = auctions_.find(aid);
  if (it == auctions_.end()) return;
  const auto a = std::move(it->second);
  auctions_.erase(it);
  c_.emit({.type = "auction_cancelled", .task = c_.task(a.task).id, .robots = {c_.id()}, .reason = reason}, out);
  if (bidders_only) {
    // Everyone who heard both announces applies the same rule and knows this one lost; its
    // bidders are told, and a robot that bids later (it missed the winner) is told then (on_bid).
    for (const auto& [bidder, b] : a.bids) c_.send(bidder, protocol::Cancel{c_.task(a.task).id, aid, reason}, out);
    withdrawn_.insert(aid);
    while (withdrawn_.size() > 64) withdrawn_.erase(withdrawn_.begin());
  } else {
    c_.send("", protocol::Cancel{c_.task(a.task).id, aid, reason}, out);
  }
  c_.retry_after[a.task] = c_.now + c_.retry_delay();
  // Robots already accepted for this auction drop it on the Cancel; so does self.
  if (c_.cur && c_.cur->auction == aid && c_.cur->auctioneer == c_.id() && a.keep.empty()) {
    c_.cur.reset();
    c_.beliefs.set_commitment(c_.beliefs.snapshot().self, -1);
  }
  if (a.phase == Phase::awarding && a.keep.empty()) c_.beliefs.mark_open(a.task);
  c_.dirty = true;
}

void Negotiator::close_auction(std::uint64_t aid, Outbox& out) {
  auto& a = auctions_.at(aid);
  if (c_.beliefs.achieved(a.task)) {
    auctions_.erase(aid);
    return;
  }
  const auto chosen = c_.fit.fill(a.task, a.keep, candidates(a));
  if (!chosen) {
    if (!stage(a, out)) cancel_auction(aid, "could not fill slots", out);
    return;
  }
  a.phase = Phase::awarding;
  a.members = a.keep;
  a.members.insert(a.members.end(), chosen->begin(), chosen->end());
  std::sort(a.members.begin(), a.members.end());
  a.accepted.insert(a.keep.begin(), a.keep.end());
  if (contains(*chosen, c_.id())) {
    a.accepted.insert(c_.id());
    c_.commit(a.task, c_.id(), aid, a.members, a.own_cost, false);
  }
  award(a, out);
}

// Partial connectivity (docs/allocation.md): robots this one cannot hear could fill the task, so
// it takes the task alone and goes to where it begins, recruiting each heartbeat (the
// understaffed rule): robots meet where their task is, in range of each other. It gives up
// after its travel and six failure timeouts more, and backs off from the task.
bool Negotiator::stage(OwnAuction& a, Outbox& out) {
  if (c_.cur || c_.next || !a.keep.empty() || !std::isfinite(a.own_cost) || !c_.fit.needs_unheard(a.task) ||
      !c_.fit.suitable(c_.beliefs.snapshot().self, a.task))
    return false;
  a.phase = Phase::awarding;
  a.members = {c_.id()};
  a.accepted = {c_.id()};
  c_.commit(a.task, c_.id(), a.id, a.members, a.own_cost, false);
  c_.cur->staged_until = c_.now + a.own_cost + 6.0 * c_.setup.config.failure_timeout;
  c_.retry_after[a.task] = c_.now + c_.retry_delay();
  award(a, out);
  return true;
}

void Negotiator::give_up_staging(Outbox& out) {
  if (!c_.cur || c_.cur->started || c_.cur->leader != c_.id() || c_.now < c_.cur->staged_until ||
      static_cast<int>(c_.cur->members.size()) >= c_.beliefs.task(c_.cur->task).reqno)
    return;
  const int t = c_.cur->task;
  const std::string reason = "no coalition came";
  std::vector<std::uint64_t> recruiting;
  for (const auto& [aid, a] : auctions_)
    if (a.task == t) recruiting.push_back(aid);
  for (const auto aid : recruiting) cancel_auction(aid, reason, out);
  // Its Award put the task in execution in others' beliefs: the Cancel of that auction voids it.
  c_.send("", protocol::Cancel{c_.task(t).id, c_.cur->auction, reason}, out);
  c_.emit({.type = "auction_cancelled", .task = c_.task(t).id, .robots = {c_.id()}, .reason = reason}, out);
  drop_task(t);
  c_.beliefs.mark_open(t);
  c_.back_off(t);
}

// Alive bidders and self (when not already a kept member), by cost then id.
std::vector<std::string> Negotiator::candidates(const OwnAuction& a) const {
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [bidder, b] : a.bids) {
    const int r = c_.beliefs.robot_index(bidder);
    if (r >= 0 && c_.beliefs.alive(r) && !contains(a.keep, bidder) && std::isfinite(b.cost))
      ranked.emplace_back(b.cost, bidder);
  }
  if (!contains(a.keep, c_.id()) && !c_.cur && std::isfinite(a.own_cost) && c_.fit.suitable(c_.beliefs.snapshot().self, a.task))
    ranked.emplace_back(a.own_cost, c_.id());
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> order;
  for (const auto& [c, r] : ranked) order.push_back(r);
  return order;
}

// An open auction still short of bids says so again (once a heartbeat): a robot that missed the
// announce bids now, one whose bid was lost bids again. Over a radio that loses a third of its
// messages, an announce and its bid both arrive for half the robots; a coalition of ten, heard
// once, would almost never fill (docs/allocation.md, Lost messages).
void Negotiator::repeat_announces(Outbox& out) {
  for (const auto& [aid, a] : auctions_)
    if (a.phase == Phase::open && a.deadline > c_.now && !c_.fit.fill(a.task, a.keep, candidates(a)))
      c_.send("", protocol::Announce{c_.task(a.task).id, a.id, a.reqno, a.own_cost, a.keep, a.deadline}, out);
}

double Negotiator::award_cost(const OwnAuction& a) const {
  double cost = a.own_cost;
  for (const auto& m : a.members)
    if (const auto b = a.bids.find(m); b != a.bids.end()) cost = std::max(cost, b->second.cost);
  return cost;
}

void Negotiator::award(OwnAuction& a, Outbox& out) {
  const double cost = award_cost(a);
  c_.send("", protocol::Award{c_.task(a.task).id, a.id, a.members, cost, a.reqno}, out);
  c_.beliefs.mark_in_execution(a.task, a.members, cost, c_.now + cost);
  if (std::all_of(a.members.begin(), a.members.end(), [&](const std::string& m) { return a.accepted.count(m); }))
    formed(a.id, out);
}

void Negotiator::formed(std::uint64_t aid, Outbox& out) {
  auto a = std::move(auctions_.at(aid));
  auctions_.erase(aid);
  c_.emit({.type = "awarded", .task = c_.task(a.task).id, .robots = a.members, .auctioneer = c_.id()}, out);
  if (auto* c = c_.commitment(a.task)) {
    c->formed_at = c_.now;
    c->members = a.members;
    if (c->exec) c->exec->set_coalition(a.members);
  }
  membership_->maybe_start(out);
}

void Negotiator::on_announce(const std::string& from, double sent, const protocol::Announce& a, const MessageIds& ids,
                        Outbox& out) {
  const int t = ids.task;
  if (t < 0) return;
  if (c_.beliefs.achieved(t)) {
    // The announcer missed its Achieved: it hears it again before its deadline (a round trip).
    c_.send(from, protocol::Achieved{a.task, {}}, out);
    return;
  }
  // Its announcer selected t, and every policy selects among tasks whose predecessors it knows
  // achieved: their Achieved may have been lost to us, and its sender failed before its statuses
  // told us (campaign seed 1, run5966: t1 done again after t2 was announced).
  for (const int p : c_.beliefs.mission().predecessors()[static_cast<std::size_t>(t)])
    if (!c_.beliefs.achieved(p)) membership_->on_achieved(p);
  auto& h = heard_[{from, a.auction}];
  const bool again = h.bid;  // a repeat of an announce it bid in: its bid may have been lost
  h.announce = a;
  h.task = t;
  h.auctioneer = from;
  h.heard_at = c_.now;
  // Our own coalition's leader regathers (lost member, reqno up): wait for the newcomers.
  if (auto* c = c_.commitment(t); c && c->leader == from && contains(a.members, c_.id())) {
    c->started = false, c->in_place = false, c->ready_sent = false, c->done_sent = false, c->ready.clear();
    c->done.clear();
    c->members = a.members;
    if (c->exec) c->exec->set_in_place(false), c->exec->set_coalition(a.members);
    return;
  }
  // Our leader auctions the task without us: it presumed us failed (we were silent too long) and
  // regathers, or its coalition ended and its Cancel or Stop did not reach us. Either way this
  // robot is out of it. Not if it announced before we committed: over a slow radio, the fresh
  // auction it withdrew when it joined the coalition it now leads arrives after the Award.
  if (auto* c = c_.commitment(t); c && c->leader == from && sent >= c->since) {
    c_.drop_commitments([&](const Commitment& m) { return &m == c; });
    c_.dirty = true;
  }
  // We execute the task: the announcer missed its Award (lost) or forgot it. Our Status tells
  // it, and it withdraws (on_status) before its deadline, a round trip (docs/protocol.md,
  // Findings 2); else the task would be done twice.
  if (c_.cur && c_.cur->task == t && c_.cur->started) {
    c_.send(from, membership_->own_status(), out);
    return;
  }
  // Same-task conflict: only the better auction goes on.
  for (auto it = auctions_.begin(); it != auctions_.end(); ++it) {
    auto& mine = it->second;
    if (mine.task != t || mine.phase == Phase::awarding) continue;
    if (better(rank(a, from), {!mine.keep.empty(), mine.own_cost, c_.id()})) {
      withdraw_auction(it->first, "same-task conflict: " + from + " bids lower", out);
      break;
    }
    // Ours is better: the other auctioneer withdraws when it hears ours. It may have missed it
    // (lost), so it hears it again, from us, before its deadline (a round trip).
    c_.send(from, protocol::Announce{c_.task(t).id, mine.id, mine.reqno, mine.own_cost, mine.keep, mine.deadline}, out);
    return;
  }
  // Several announces for one task (every idle robot that selected it announced at once): only
  // the best goes on, so a bid in any other would be wasted; bid in the best one heard.
  if (const auto b = round_best_.find(a.task); b != round_best_.end() && b->second != std::pair{from, a.auction})
    return;
  maybe_bid(from, h, out, again);
}

void Negotiator::rank_announces(const Inbox& inbox) {
  round_best_.clear();
  std::map<std::string_view, const protocol::Message*, std::less<>> best;
  std::size_t announces = 0;
  for (const auto& d : inbox) {
    const auto* m = d.message;
    const auto* a = std::get_if<protocol::Announce>(&m->body);
    if (!a || m->sender == c_.id()) continue;
    ++announces;
    auto [it, fresh] = best.try_emplace(a->task, m);
    if (fresh) continue;
    const auto& b = std::get<protocol::Announce>(it->second->body);
    if (better(rank(*a, m->sender), rank(b, it->second->sender))) it->second = m;
  }
  if (best.size() == announces) return;  // one announce per task: nothing to choose (the common case)
  for (const auto& [task, m] : best)
    round_best_.emplace(std::string(task), std::pair{m->sender, std::get<protocol::Announce>(m->body).auction});
}

void Negotiator::bid_in_best(int t, Outbox& out) {
  HeardAuction* best = nullptr;
  for (auto& [key, h] : heard_)
    if (h.task == t &&
        (!best || better(rank(h.announce, key.first), rank(best->announce, best->auctioneer))))
      best = &h;
  if (best) maybe_bid(best->auctioneer, *best, out);
}

void Negotiator::maybe_bid(const std::string& auctioneer, HeardAuction& h, Outbox& out, bool again) {
  const int t = h.task;
  if ((h.bid && !again) || t < 0 || c_.beliefs.achieved(t) || contains(h.announce.members, c_.id())) return;
  if (!c_.fit.suitable(c_.beliefs.snapshot().self, t) || !c_.beliefs.predecessors_achieved(t)) return;
  if (!auctions_.empty() || c_.next) return;      // an auctioneer is bound to its own intention
  if (c_.cur && c_.cur->task == t) return;
  if (c_.cur && c_.cur->members.size() > 1) return;  // leaving a coalition would stall it
  // Alone and short: it would leave its task for this one, from where it stands.
  const bool alone = c_.cur && alone_short(*c_.cur, c_.id(), c_.beliefs.task(c_.cur->task).reqno);
  double c = c_.my_cost(t);
  if (alone && std::isfinite(c)) c = c_.barred_now(t) ? kInf : c_.cost_from(t, c_.state.pose);
  if (!std::isfinite(c)) return;
  if (!h.bid) c_.emit({.type = "bid", .task = h.announce.task, .robots = {c_.id()}, .cost = c, .auctioneer = auctioneer}, out);
  h.bid = true;
  c_.send(auctioneer, protocol::Bid{h.announce.task, h.announce.auction, auctioneer, c, c_.cur.has_value() && !alone}, out);
}

// Algorithm 3's "join the coalition": bid in its open re-recruit if there is one (its announce
// may have come while this robot was bound to an auction of its own), else ask its leader to
// re-recruit now rather than at its next heartbeat. The request is a Bid with auction 0 (auction
// ids are announce sequence numbers, never 0), at most once a heartbeat period per task.
void Negotiator::join(int t, Outbox& out) {
  const auto& b = c_.beliefs.task(t);
  if (b.state() != TaskState::in_execution || b.coalition.empty() || c_.commitment(t)) return;
  bool open = false;
  for (auto& [key, h] : heard_)
    if (h.task == t) {
      open = true;
      maybe_bid(h.auctioneer, h, out);
    }
  if (open) return;
  if (const auto it = join_asked_.find(t); it != join_asked_.end() && c_.now < it->second) return;
  join_asked_[t] = c_.now + std::max(c_.setup.config.heartbeat_period, c_.round_trip());
  std::vector<std::string> members;
  for (const int r : b.coalition) members.push_back(c_.beliefs.robot_id(r));
  const auto aw = award_of_.find(t);
  const std::string leader = leader_of(aw != award_of_.end() ? aw->second.first : std::string(), members);
  const double c = c_.my_cost(t);
  if (!std::isfinite(c)) return;
  c_.emit({.type = "join_requested", .task = c_.task(t).id, .robots = {c_.id()}, .cost = c, .auctioneer = leader}, out);
  c_.send(leader, protocol::Bid{c_.task(t).id, 0, leader, c, c_.cur.has_value()}, out);
}

// The leader of a coalition short of members re-recruits at once; an open re-recruit takes the
// request as a bid. A full coalition has no place to offer (join_when: cheaper only helps when the
// coalition re-recruits anyway).
void Negotiator::on_join_request(const std::string& from, const protocol::Bid& b, Outbox& out) {
  const int t = c_.beliefs.task_index(b.task);
  if (b.auctioneer != c_.id() || t < 0 || !c_.cur || c_.cur->task != t || c_.cur->leader != c_.id()) return;
  if (static_cast<int>(c_.cur->members.size()) >= c_.beliefs.task(t).reqno || contains(c_.cur->members, from)) return;
  for (auto& [aid, a] : auctions_)
    if (a.task == t) {
      if (a.phase == Phase::open) a.bids[from] = protocol::Bid{b.task, aid, c_.id(), b.cost, b.busy};
      return;
    }
  membership_->recruit("join request from " + from, out);
}

void Negotiator::on_bid(const std::string& from, const protocol::Bid& b, Outbox& out) {
  if (b.auctioneer != c_.id()) return;
  if (withdrawn_.count(b.auction)) {
    c_.send(from, protocol::Cancel{b.task, b.auction, "withdrawn: same-task conflict"}, out);
    return;
  }
  const auto it = auctions_.find(b.auction);
  // A late bid (auction closed, awarded or cancelled) is ignored: the auction went on without it.
  if (it == auctions_.end() || it->second.phase == Phase::awarding || c_.task(it->second.task).id != b.task) return;
  it->second.bids[from] = b;
}

// An auction of `auctioneer` for a task has ended (awarded or cancelled): the fresh auctions of
// the same task that it outranked were withdrawn without telling us (we did not bid in them).
void Negotiator::forget_outranked(const std::string& auctioneer, std::uint64_t auction) {
  const auto it = heard_.find({auctioneer, auction});
  if (it == heard_.end()) return;
  const auto& w = it->second.announce;
  const int task = it->second.task;
  std::erase_if(heard_, [&](const auto& kv) {
    const auto& h = kv.second.announce;
    return kv.first != it->first && kv.second.task == task && h.members.empty() &&
           better(rank(w, auctioneer), rank(h, kv.first.first));
  });
}

void Negotiator::on_award(const std::string& from, const protocol::Award& a, const MessageIds& ids, Outbox& out) {
  forget_outranked(from, a.auction);
  heard_.erase({from, a.auction});  // the auction is closed
  const int t = ids.task;
  if (t < 0 || c_.beliefs.achieved(t)) return;
  c_.beliefs.mark_in_execution(t, ids.members, a.cost, c_.now + a.cost);
  // Self's commitment is its own to know: an award it will decline must not overwrite it.
  c_.beliefs.set_commitment(c_.beliefs.snapshot().self, c_.cur ? c_.cur->task : -1);
  award_of_[t] = {from, a.auction};
  c_.dirty = true;
  if (!contains(a.members, c_.id())) {
    // Replaced (the auctioneer took our reply for a decline, or a retransmission crossed it):
    // the commitment that Award gave is void.
    // Or our leader awarded the task again without us: it presumed us failed. If we had started,
    // we stop, and say so: the log would otherwise keep us in the task.
    const auto replaced = [&](const Commitment& c) {
      return c.task == t && ((c.auctioneer == from && c.auction == a.auction && !c.started) || c.leader == from);
    };
    if (c_.cur && replaced(*c_.cur) && c_.cur->started)
      c_.emit({.type = "task_stopped", .task = a.task, .robots = {c_.id()}, .reason = "left out by " + from}, out);
    c_.drop_commitments(replaced);
    std::erase_if(pending_awards_, [&](const auto& p) { return p.first == from && p.second.auction == a.auction; });
    // Awarded elsewhere: our own fresh auction for the same task has lost.
    withdraw_fresh(t, "task awarded by " + from, out);
    return;
  }
  pending_awards_.emplace_back(from, a);
}

void Negotiator::resolve_awards(Outbox& out) {
  if (pending_awards_.empty()) return;
  auto pending = std::move(pending_awards_);
  pending_awards_.clear();
  // One auction's Award twice in a round (a re-send after a member declined): the later one
  // stands; answering both would accept it and then decline it as "lost the tie-break".
  for (std::size_t i = 0; i < pending.size(); ++i)
    for (std::size_t j = i + 1; j < pending.size(); ++j)
      if (pending[j].first == pending[i].first && pending[j].second.auction == pending[i].second.auction) {
        pending[i].first.clear();
        break;
      }
  std::erase_if(pending, [](const auto& p) { return p.first.empty(); });
  auto reply = [&](const std::string& to, const protocol::Award& a, bool ok, const std::string& why) {
    if (!ok) c_.declined[{to, a.auction}] = c_.now;
    // Declined as the coalition's leader: members that accepted wait on us. If the auctioneer's
    // Cancel misses one, its Ready comes here, and is answered with a Stop (on_ready).
    if (!ok && leader_of(to, a.members) == c_.id())
      if (const int t = c_.beliefs.task_index(a.task); t >= 0) c_.led.insert(t);
    c_.send(to, protocol::Reply{a.task, a.auction, to, ok, why}, out);
  };
  // An Award of an auction this robot declined: it was replaced there, so it declines again.
  std::erase_if(pending, [&](const auto& p) {
    if (!c_.declined.contains({p.first, p.second.auction})) return false;
    reply(p.first, p.second, false, "declined before");
    return true;
  });
  if (pending.empty()) return;
  // Awards for what we already hold (a retransmission, or new members): accept again.
  std::vector<std::pair<std::string, protocol::Award>> fresh;
  for (auto& [from, a] : pending) {
    const int t = c_.beliefs.task_index(a.task);
    if (auto* c = c_.commitment(t); c && (c->auctioneer == from || c->leader == from)) {
      c->members = a.members;
      if (c->exec) c->exec->set_coalition(a.members);
      reply(from, a, true, "");
      // A member declined and was replaced: the lowest id, hence the leader, may have changed.
      membership_->take_leader(*c, leader_of(from, a.members), out);
    } else if (c_.commitment(t)) {
      // Another auctioneer's award for a task this robot already holds (its bid went out before
      // it committed): one commitment per task, or it would do the task again once achieved.
      reply(from, a, false, "already committed to " + a.task);
    } else {
      fresh.push_back({from, a});
    }
  }
  if (fresh.empty()) return;
  // An award for a task we are auctioning ourselves (we missed its announce or first award):
  // the coalition already exists, so our auction gives way and we join.
  for (const auto& [from, a] : fresh) {
    withdraw_fresh(c_.beliefs.task_index(a.task), "joined the coalition of " + from, out);
  }
  // Different-task conflict: several awards at once, only one can be taken — the tie-break rule
  // (GPR by default) decides, the same way on every robot.
  auto claim = [&](const std::pair<std::string, protocol::Award>& p) {
    return AuctionClaim{p.second.task, p.second.reqno, p.second.cost, p.first};
  };
  std::size_t best = 0;
  for (std::size_t i = 1; i < fresh.size(); ++i)
    if (c_.setup.tie_break ? c_.setup.tie_break->wins(claim(fresh[i]), claim(fresh[best]))
                         : fresh[i].second.cost < fresh[best].second.cost)
      best = i;
  const bool alone = c_.cur && !c_.next && alone_short(*c_.cur, c_.id(), c_.beliefs.task(c_.cur->task).reqno);
  const bool can_take = !auctions_.empty() ? false : (!c_.cur || (!c_.next && c_.cur->members.size() <= 1));
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const auto& [from, a] = fresh[i];
    if (i == best && can_take) {
      const int t = c_.beliefs.task_index(a.task);
      if (alone) {
        // It leaves the task it held alone (its bid was from where it stands): open again.
        const int old = c_.cur->task;
        c_.emit({.type = "yielded", .task = c_.task(old).id, .robots = {c_.id()}, .for_task = a.task}, out);
        c_.send("", protocol::Stop{c_.task(old).id, {c_.id()}, "left for " + a.task}, out);
        drop_task(old);
        c_.beliefs.mark_open(old);
      }
      c_.commit(t, from, a.auction, a.members, a.cost, c_.cur.has_value());
      reply(from, a, true, "");
    } else {
      reply(from, a, false, i == best ? "committed elsewhere" : "lost the tie-break to " + fresh[best].second.task);
    }
  }
}

void Negotiator::on_reply(const std::string& from, const protocol::Reply& r, Outbox& out) {
  if (r.auctioneer != c_.id()) return;
  const auto it = auctions_.find(r.auction);
  if (it == auctions_.end() || it->second.phase == Phase::open) return;
  auto& a = it->second;
  if (!contains(a.members, from)) return;
  if (r.accept) {
    a.accepted.insert(from);
    if (std::all_of(a.members.begin(), a.members.end(), [&](const std::string& m) { return a.accepted.count(m); }))
      formed(a.id, out);
    return;
  }
  // Declined: fill its place from the remaining bids, or give up.
  a.declined.insert(from);
  a.members.erase(std::find(a.members.begin(), a.members.end(), from));
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [bidder, b] : a.bids) {
    const int ri = c_.beliefs.robot_index(bidder);
    if (ri >= 0 && c_.beliefs.alive(ri) && !a.declined.count(bidder) && !contains(a.members, bidder) &&
        std::isfinite(b.cost))
      ranked.emplace_back(b.cost, bidder);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> order;
  for (const auto& [c, b] : ranked) order.push_back(b);
  const auto more = c_.fit.fill(a.task, a.members, order);
  if (!more) {
    cancel_auction(a.id, "could not fill slots (" + from + " declined: " + r.reason + ")", out);
    return;
  }
  a.members.insert(a.members.end(), more->begin(), more->end());
  std::sort(a.members.begin(), a.members.end());
  if (auto* c = c_.commitment(a.task)) c->members = a.members;
  award(a, out);
}

void Negotiator::on_cancel(const std::string& from, const protocol::Cancel& c, Outbox& out) {
  // A re-recruiting auction (its announce named the coalition kept) that fails leaves that
  // coalition holding the task; only a fresh auction's Cancel frees it.
  std::optional<std::vector<std::string>> kept;
  bool had_bid = false;
  if (const auto h = heard_.find({from, c.auction}); h != heard_.end()) {
    if (!h->second.announce.members.empty()) kept = h->second.announce.members;
    had_bid = h->second.bid;
  }
  forget_outranked(from, c.auction);
  heard_.erase({from, c.auction});
  // An Award of this auction that arrived in the same round waits in pending_awards_ until
  // resolve_awards(); the Cancel supersedes it, or we would commit to a coalition that will
  // never form (and hold the task forever, announcing it as ours in every Status: issue 4).
  std::erase_if(pending_awards_, [&](const auto& p) { return p.first == from && p.second.auction == c.auction; });
  const int t = c_.beliefs.task_index(c.task);
  if (t < 0) return;
  // Our bid was in the auction that lost: the one that won may still be open for it.
  if (had_bid && !c.reason.starts_with("could not fill")) bid_in_best(t, out);
  // Nobody could staff it just now: everyone waits a heartbeat before trying it again, or all
  // idle robots would re-announce it at once (the same-task conflict rule then picks one, and
  // the others bid in it).
  if (c.reason.starts_with("could not fill")) c_.retry_after[t] = c_.now + c_.setup.config.heartbeat_period;
  c_.drop_commitments([&](const Commitment& m) { return m.auctioneer == from && m.auction == c.auction && !m.started; });
  const auto& b = c_.beliefs.task(t);
  const int r = c_.beliefs.robot_index(from);
  // The coalition in the beliefs came from this auction's Award: the auctioneer's Cancel voids
  // it for every member, whether or not the auctioneer is one of them (issue 4).
  const auto aw = award_of_.find(t);
  const bool from_this_award = aw != award_of_.end() && aw->second == std::pair{from, c.auction};
  const bool from_member = std::find(b.coalition.begin(), b.coalition.end(), r) != b.coalition.end();
  if (b.state() == TaskState::in_execution && (from_this_award || from_member)) {
    if (kept) {
      c_.beliefs.mark_in_execution(t, *kept, b.precinfo.execution_cost, b.precinfo.estimated_achievement_time);
      c_.beliefs.set_commitment(c_.beliefs.snapshot().self, c_.cur ? c_.cur->task : -1);
      // A kept member took the failed re-recruit's members from its Award: back to who stays.
      // Only our own leader's: a member that presumed our leader failed before we did re-recruits
      // without it, and taking its list would drop the leader from ours before we presume it
      // failed, so we never would and would wait on it for good (campaign seed 9, run1972).
      if (auto* mine = c_.commitment(t); mine && contains(*kept, c_.id()) && mine->leader == from) {
        mine->members = *kept;
        if (mine->exec) mine->exec->set_coalition(*kept);
      }
    } else if (!c_.commitment(t)) {
      c_.beliefs.mark_open(t);
    }
  }
  c_.dirty = true;
}

void Negotiator::drop_task(int t) {
  c_.drop_commitments([t](const Commitment& c) { return c.task == t; });
  for (auto it = auctions_.begin(); it != auctions_.end();)
    it = it->second.task == t ? auctions_.erase(it) : std::next(it);
  c_.dirty = true;
}

// Announcement storms: when a task becomes eligible, every idle suitable robot's policy tends
// to pick it in the same tick, and each announce, conflict cancel and re-bid reached the whole
// team (O(n^2) per task). An idle robot therefore leaves a fresh announce to the lowest-id
// robot it believes alive, idle and suitable for the task; it bids in that auction when the
// announce arrives, and announces itself in the quiet round (or its next tick) only if nobody
// announced the task by then. Who announces does not choose the coalition (the bids do), and
// the same-task conflict rule still settles the auctions that do start together. Off unless
// `agent.defer_announce: true` (PSPLIB's lean traffic turns it on; all 480 j30 instances are
// achieved with it), because on cost ties it changes which robot auctions.
bool Negotiator::defers_announce(int t) const {
  if (!defer_announce_) return false;
  const auto& robots = c_.beliefs.snapshot().robots;
  const int self = c_.beliefs.snapshot().self;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (static_cast<int>(r) == self || !robots[r].alive || robots[r].task >= 0) continue;
    if (!(robots[r].id < c_.id()) || !c_.fit.suitable(static_cast<int>(r), t)) continue;
    // Only to a robot whose cost, from where we believe it is, equals ours: the same-task
    // conflict rule would let the lower id win anyway, so no auction is lost by deferring.
    const auto& spec = c_.setup.team->robots[r];  // beliefs hold the team in its order
    const auto& n = c_.beliefs.news(static_cast<int>(r));
    if (!n.known_position) continue;
    const CostFunction* f = c_.cost_function_of[static_cast<std::size_t>(t)];
    if (!f) continue;
    const CostQuery q{c_.task(t), spec, Pose2{n.position, 0.0}, c_.view, c_.type_of[static_cast<std::size_t>(t)]};
    if (f->cost(q) == c_.cost_from(t, c_.state.pose)) return true;
  }
  return false;
}

void Negotiator::announce_deferred(Outbox& out) {
  if (deferred_ < 0) return;
  const int t = deferred_;
  deferred_ = -1;
  c_.dirty = true;  // whatever happens now, look again next tick (a back-off may block it here)
  if (c_.cur || c_.next || !auctions_.empty() || c_.beliefs.task(t).state() != TaskState::open) return;
  if (const auto it = c_.retry_after.find(t); it != c_.retry_after.end() && c_.now < it->second) return;
  for (const auto& [key, h] : heard_)
    if (h.task == t) return;  // announced by someone else: our bid is in
  if (!c_.fit.staffable_now(t)) return;
  open_auction(t, {}, out);
}

// Acts on the selection's decision (the Agent ran the policy).
void Negotiator::act(const selection::Decision& d, Outbox& out) {
  using K = selection::DecisionKind;
  if (d.kind == K::join && d.task >= 0) return join(d.task, out);
  if (d.task < 0 || (d.kind != K::auction && d.kind != K::begin_directly)) return;
  if (c_.beliefs.task(d.task).state() != TaskState::open) return;
  if (const auto it = c_.retry_after.find(d.task); it != c_.retry_after.end() && c_.now < it->second) {
    c_.dirty = true;  // look again once the back-off has passed
    return;
  }
  // Someone's auction for it is open: bid there (already done on its announce) rather than
  // start a competing one.
  for (const auto& [key, h] : heard_)
    if (h.task == d.task) return;
  if (!c_.fit.staffable_now(d.task)) return;  // re-decided when beliefs change (a robot frees up)
  // Our bid is out in another's auction that has not ended yet: an auction of our own would
  // bind us, and we would decline the Award our bid asked for (campaign seed 1, run753: two
  // robots that each needed the other, over a 1 s latency, never formed either coalition).
  if (!c_.cur)
    for (const auto& [key, h] : heard_)
      if (h.bid && h.announce.deadline > 0 && c_.now <= h.announce.deadline + c_.path_delay() + c_.dt) {
        c_.dirty = true;
        return;
      }
  if (!c_.cur && !(deferred_ == d.task && deferred_at_ < c_.now) && defers_announce(d.task)) {
    deferred_ = d.task, deferred_at_ = c_.now;
    return;
  }
  deferred_ = -1;
  if (c_.cur) {
    // Task switching: a solo robot yields its task when the new one is cheaper by the margin.
    const double keep = c_.remaining(*c_.cur), other = c_.cost_from(d.task, c_.state.pose);
    if (!(other < (1.0 - c_.setup.config.switch_margin) * keep)) return;
    const auto& old = c_.task(c_.cur->task).id;
    c_.emit({.type = "yielded", .task = old, .robots = {c_.id()}, .for_task = c_.task(d.task).id}, out);
    if (c_.cur->started) c_.emit({.type = "task_stopped", .task = old, .robots = {c_.id()}, .reason = "yielded"}, out);
    c_.send("", protocol::Yield{old, c_.task(d.task).id}, out);
    c_.send("", protocol::Stop{old, {c_.id()}, "yielded"}, out);
    c_.beliefs.mark_open(c_.cur->task);
    c_.cur.reset();
    c_.beliefs.set_commitment(c_.beliefs.snapshot().self, -1);
  }
  open_auction(d.task, {}, out);
}

}  // namespace demir::agent
