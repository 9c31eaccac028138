// Contract-Net negotiation (Sec. IV-C): announce, bid, award, accept/decline, coalition start,
// and the conflict rules of Sec. IV-D. docs/allocation.md explains each rule.
#include <demir/agent/agent.hpp>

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

void Agent::open_auction(int t, std::vector<std::string> keep, Outbox& out) {
  OwnAuction a;
  a.id = seq_ + 1;  // the announce's own sequence number: unique per auctioneer
  a.task = t;
  a.reqno = beliefs_.task(t).reqno;
  a.own_cost = keep.empty() ? my_cost(t) : cost_from(t, state_.pose);
  const double window = auction_window();
  a.deadline = window > 0 ? now_ + window : 0.0;
  a.keep = std::move(keep);
  led_.insert(t);
  emit({.type = "auction_opened", .task = task(t).id, .robots = {id()}, .cost = a.own_cost, .reqno = a.reqno}, out);
  send("", protocol::Announce{task(t).id, a.id, a.reqno, a.own_cost, a.keep, a.deadline}, out);
  auctions_[a.id] = std::move(a);
}

void Agent::withdraw_auction(std::uint64_t aid, const std::string& reason, Outbox& out) {
  const auto it = auctions_.find(aid);
  if (it == auctions_.end()) return;
  // Awarded or re-recruiting auctions live in others' beliefs: only a broadcast undoes them.
  cancel_auction(aid, reason, out, !it->second.awarding && it->second.keep.empty());
}

void Agent::cancel_auction(std::uint64_t aid, const std::string& reason, Outbox& out, bool bidders_only) {
  const auto it = auctions_.find(aid);
  if (it == auctions_.end()) return;
  const auto a = std::move(it->second);
  auctions_.erase(it);
  emit({.type = "auction_cancelled", .task = task(a.task).id, .robots = {id()}, .reason = reason}, out);
  if (bidders_only) {
    // Everyone who heard both announces applies the same rule and knows this one lost; its
    // bidders are told, and a robot that bids later (it missed the winner) is told then (on_bid).
    for (const auto& [bidder, b] : a.bids) send(bidder, protocol::Cancel{task(a.task).id, aid, reason}, out);
    withdrawn_.insert(aid);
    while (withdrawn_.size() > 64) withdrawn_.erase(withdrawn_.begin());
  } else {
    send("", protocol::Cancel{task(a.task).id, aid, reason}, out);
  }
  retry_after_[a.task] = now_ + retry_delay();
  // Robots already accepted for this auction drop it on the Cancel; so does self.
  if (cur_ && cur_->auction == aid && cur_->auctioneer == id() && a.keep.empty()) {
    cur_.reset();
    beliefs_.set_commitment(beliefs_.snapshot().self, -1);
  }
  if (a.awarding && a.keep.empty()) beliefs_.mark_open(a.task);
  dirty_ = true;
}

void Agent::close_auction(std::uint64_t aid, Outbox& out) {
  auto& a = auctions_.at(aid);
  if (beliefs_.achieved(a.task)) {
    auctions_.erase(aid);
    return;
  }
  const auto chosen = fill(a.task, a.keep, candidates(a));
  if (!chosen) {
    if (!stage(a, out)) cancel_auction(aid, "could not fill slots", out);
    return;
  }
  a.awarding = true;
  a.members = a.keep;
  a.members.insert(a.members.end(), chosen->begin(), chosen->end());
  std::sort(a.members.begin(), a.members.end());
  a.accepted.insert(a.keep.begin(), a.keep.end());
  if (contains(*chosen, id())) {
    a.accepted.insert(id());
    commit(a.task, id(), aid, a.members, a.own_cost, false);
  }
  award(a, out);
}

// Partial connectivity (docs/allocation.md): robots this one cannot hear could fill the task, so
// it takes the task alone and goes to where it begins, recruiting each heartbeat (the
// understaffed rule): robots meet where their task is, in range of each other. It gives up
// after its travel and six failure timeouts more, and backs off from the task.
bool Agent::stage(OwnAuction& a, Outbox& out) {
  if (cur_ || next_ || !a.keep.empty() || !std::isfinite(a.own_cost) || !needs_unheard(a.task) ||
      !suitable(beliefs_.snapshot().self, a.task))
    return false;
  a.awarding = true;
  a.members = {id()};
  a.accepted = {id()};
  commit(a.task, id(), a.id, a.members, a.own_cost, false);
  cur_->staged_until = now_ + a.own_cost + 6.0 * setup_.config.failure_timeout;
  retry_after_[a.task] = now_ + retry_delay();
  award(a, out);
  return true;
}

void Agent::give_up_staging(Outbox& out) {
  if (!cur_ || cur_->started || cur_->leader != id() || now_ < cur_->staged_until ||
      static_cast<int>(cur_->members.size()) >= beliefs_.task(cur_->task).reqno)
    return;
  const int t = cur_->task;
  const std::string reason = "no coalition came";
  std::vector<std::uint64_t> recruiting;
  for (const auto& [aid, a] : auctions_)
    if (a.task == t) recruiting.push_back(aid);
  for (const auto aid : recruiting) cancel_auction(aid, reason, out);
  // Its Award put the task in execution in others' beliefs: the Cancel of that auction voids it.
  send("", protocol::Cancel{task(t).id, cur_->auction, reason}, out);
  emit({.type = "auction_cancelled", .task = task(t).id, .robots = {id()}, .reason = reason}, out);
  drop_task(t);
  beliefs_.mark_open(t);
  back_off(t);
}

// Alive bidders and self (when not already a kept member), by cost then id.
std::vector<std::string> Agent::candidates(const OwnAuction& a) const {
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [bidder, b] : a.bids) {
    const int r = beliefs_.robot_index(bidder);
    if (r >= 0 && beliefs_.alive(r) && !contains(a.keep, bidder) && std::isfinite(b.cost))
      ranked.emplace_back(b.cost, bidder);
  }
  if (!contains(a.keep, id()) && !cur_ && std::isfinite(a.own_cost) && suitable(beliefs_.snapshot().self, a.task))
    ranked.emplace_back(a.own_cost, id());
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> order;
  for (const auto& [c, r] : ranked) order.push_back(r);
  return order;
}

// An open auction still short of bids says so again (once a heartbeat): a robot that missed the
// announce bids now, one whose bid was lost bids again. Over a radio that loses a third of its
// messages, an announce and its bid both arrive for half the robots; a coalition of ten, heard
// once, would almost never fill (docs/allocation.md, Lost messages).
void Agent::repeat_announces(Outbox& out) {
  for (const auto& [aid, a] : auctions_)
    if (!a.awarding && a.deadline > now_ && !fill(a.task, a.keep, candidates(a)))
      send("", protocol::Announce{task(a.task).id, a.id, a.reqno, a.own_cost, a.keep, a.deadline}, out);
}

void Agent::award(OwnAuction& a, Outbox& out) {
  double cost = a.own_cost;
  for (const auto& m : a.members)
    if (const auto b = a.bids.find(m); b != a.bids.end()) cost = std::max(cost, b->second.cost);
  send("", protocol::Award{task(a.task).id, a.id, a.members, cost, a.reqno}, out);
  beliefs_.mark_in_execution(a.task, a.members, cost, now_ + cost);
  if (std::all_of(a.members.begin(), a.members.end(), [&](const std::string& m) { return a.accepted.count(m); }))
    formed(a.id, out);
}

void Agent::formed(std::uint64_t aid, Outbox& out) {
  auto a = std::move(auctions_.at(aid));
  auctions_.erase(aid);
  emit({.type = "awarded", .task = task(a.task).id, .robots = a.members, .auctioneer = id()}, out);
  if (auto* c = commitment(a.task)) {
    c->formed_at = now_;
    c->members = a.members;
    if (c->exec) c->exec->set_coalition(a.members);
  }
  maybe_start(out);
}

void Agent::on_announce(const std::string& from, double sent, const protocol::Announce& a, const MessageIds& ids,
                        Outbox& out) {
  const int t = ids.task;
  if (t < 0) return;
  if (beliefs_.achieved(t)) {
    // The announcer missed its Achieved: it hears it again before its deadline (a round trip).
    send(from, protocol::Achieved{a.task, {}}, out);
    return;
  }
  // Its announcer selected t, and every policy selects among tasks whose predecessors it knows
  // achieved: their Achieved may have been lost to us, and its sender failed before its statuses
  // told us (campaign seed 1, run5966: t1 done again after t2 was announced).
  for (const int p : beliefs_.mission().predecessors()[static_cast<std::size_t>(t)])
    if (!beliefs_.achieved(p)) on_achieved(p);
  auto& h = heard_[{from, a.auction}];
  const bool again = h.bid;  // a repeat of an announce it bid in: its bid may have been lost
  h.announce = a;
  h.task = t;
  h.auctioneer = from;
  h.heard_at = now_;
  // Our own coalition's leader regathers (lost member, reqno up): wait for the newcomers.
  if (auto* c = commitment(t); c && c->leader == from && contains(a.members, id())) {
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
  if (auto* c = commitment(t); c && c->leader == from && sent >= c->since) {
    drop_commitments([&](const Commitment& m) { return &m == c; });
    dirty_ = true;
  }
  // We execute the task: the announcer missed its Award (lost) or forgot it. Our Status tells
  // it, and it withdraws (on_status) before its deadline, a round trip (docs/protocol.md,
  // Findings 2); else the task would be done twice.
  if (cur_ && cur_->task == t && cur_->started) {
    send(from, own_status(), out);
    return;
  }
  // Same-task conflict: only the better auction goes on.
  for (auto it = auctions_.begin(); it != auctions_.end(); ++it) {
    auto& mine = it->second;
    if (mine.task != t || mine.awarding) continue;
    if (better(rank(a, from), {!mine.keep.empty(), mine.own_cost, id()})) {
      withdraw_auction(it->first, "same-task conflict: " + from + " bids lower", out);
      break;
    }
    // Ours is better: the other auctioneer withdraws when it hears ours. It may have missed it
    // (lost), so it hears it again, from us, before its deadline (a round trip).
    send(from, protocol::Announce{task(t).id, mine.id, mine.reqno, mine.own_cost, mine.keep, mine.deadline}, out);
    return;
  }
  // Several announces for one task (every idle robot that selected it announced at once): only
  // the best goes on, so a bid in any other would be wasted; bid in the best one heard.
  if (const auto b = round_best_.find(a.task); b != round_best_.end() && b->second != std::pair{from, a.auction})
    return;
  maybe_bid(from, h, out, again);
}

void Agent::rank_announces(const Inbox& inbox) {
  round_best_.clear();
  std::map<std::string_view, const protocol::Message*, std::less<>> best;
  std::size_t announces = 0;
  for (const auto& d : inbox) {
    const auto* m = d.message;
    const auto* a = std::get_if<protocol::Announce>(&m->body);
    if (!a || m->sender == id()) continue;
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

void Agent::bid_in_best(int t, Outbox& out) {
  HeardAuction* best = nullptr;
  for (auto& [key, h] : heard_)
    if (h.task == t &&
        (!best || better(rank(h.announce, key.first), rank(best->announce, best->auctioneer))))
      best = &h;
  if (best) maybe_bid(best->auctioneer, *best, out);
}

void Agent::maybe_bid(const std::string& auctioneer, HeardAuction& h, Outbox& out, bool again) {
  const int t = h.task;
  if ((h.bid && !again) || t < 0 || beliefs_.achieved(t) || contains(h.announce.members, id())) return;
  if (!suitable(beliefs_.snapshot().self, t) || !beliefs_.predecessors_achieved(t)) return;
  if (!auctions_.empty() || next_) return;      // an auctioneer is bound to its own intention
  if (cur_ && cur_->task == t) return;
  if (cur_ && cur_->members.size() > 1) return;  // leaving a coalition would stall it
  // Alone and short: it would leave its task for this one, from where it stands.
  const bool alone = cur_ && alone_short(*cur_, id(), beliefs_.task(cur_->task).reqno);
  double c = my_cost(t);
  if (alone && std::isfinite(c)) c = barred_now(t) ? kInf : cost_from(t, state_.pose);
  if (!std::isfinite(c)) return;
  if (!h.bid) emit({.type = "bid", .task = h.announce.task, .robots = {id()}, .cost = c, .auctioneer = auctioneer}, out);
  h.bid = true;
  send(auctioneer, protocol::Bid{h.announce.task, h.announce.auction, auctioneer, c, cur_.has_value() && !alone}, out);
}

// Algorithm 3's "join the coalition": bid in its open re-recruit if there is one (its announce
// may have come while this robot was bound to an auction of its own), else ask its leader to
// re-recruit now rather than at its next heartbeat. The request is a Bid with auction 0 (auction
// ids are announce sequence numbers, never 0), at most once a heartbeat period per task.
void Agent::join(int t, Outbox& out) {
  const auto& b = beliefs_.task(t);
  if (b.state() != TaskState::in_execution || b.coalition.empty() || commitment(t)) return;
  bool open = false;
  for (auto& [key, h] : heard_)
    if (h.task == t) {
      open = true;
      maybe_bid(h.auctioneer, h, out);
    }
  if (open) return;
  if (const auto it = join_asked_.find(t); it != join_asked_.end() && now_ < it->second) return;
  join_asked_[t] = now_ + std::max(setup_.config.heartbeat_period, round_trip());
  std::vector<std::string> members;
  for (const int r : b.coalition) members.push_back(beliefs_.robot_id(r));
  const auto aw = award_of_.find(t);
  const std::string leader = leader_of(aw != award_of_.end() ? aw->second.first : std::string(), members);
  const double c = my_cost(t);
  if (!std::isfinite(c)) return;
  emit({.type = "join_requested", .task = task(t).id, .robots = {id()}, .cost = c, .auctioneer = leader}, out);
  send(leader, protocol::Bid{task(t).id, 0, leader, c, cur_.has_value()}, out);
}

// The leader of a coalition short of members re-recruits at once; an open re-recruit takes the
// request as a bid. A full coalition has no place to offer (join_when: cheaper only helps when the
// coalition re-recruits anyway).
void Agent::on_join_request(const std::string& from, const protocol::Bid& b, Outbox& out) {
  const int t = beliefs_.task_index(b.task);
  if (b.auctioneer != id() || t < 0 || !cur_ || cur_->task != t || cur_->leader != id()) return;
  if (static_cast<int>(cur_->members.size()) >= beliefs_.task(t).reqno || contains(cur_->members, from)) return;
  for (auto& [aid, a] : auctions_)
    if (a.task == t) {
      if (!a.awarding) a.bids[from] = protocol::Bid{b.task, aid, id(), b.cost, b.busy};
      return;
    }
  recruit("join request from " + from, out);
}

void Agent::on_bid(const std::string& from, const protocol::Bid& b, Outbox& out) {
  if (b.auctioneer != id()) return;
  if (withdrawn_.count(b.auction)) {
    send(from, protocol::Cancel{b.task, b.auction, "withdrawn: same-task conflict"}, out);
    return;
  }
  const auto it = auctions_.find(b.auction);
  // A late bid (auction closed, awarded or cancelled) is ignored: the auction went on without it.
  if (it == auctions_.end() || it->second.awarding || task(it->second.task).id != b.task) return;
  it->second.bids[from] = b;
}

// An auction of `auctioneer` for a task has ended (awarded or cancelled): the fresh auctions of
// the same task that it outranked were withdrawn without telling us (we did not bid in them).
void Agent::forget_outranked(const std::string& auctioneer, std::uint64_t auction) {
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

void Agent::on_award(const std::string& from, const protocol::Award& a, const MessageIds& ids, Outbox& out) {
  forget_outranked(from, a.auction);
  heard_.erase({from, a.auction});  // the auction is closed
  const int t = ids.task;
  if (t < 0 || beliefs_.achieved(t)) return;
  beliefs_.mark_in_execution(t, ids.members, a.cost, now_ + a.cost);
  // Self's commitment is its own to know: an award it will decline must not overwrite it.
  beliefs_.set_commitment(beliefs_.snapshot().self, cur_ ? cur_->task : -1);
  award_of_[t] = {from, a.auction};
  dirty_ = true;
  if (!contains(a.members, id())) {
    // Replaced (the auctioneer took our reply for a decline, or a retransmission crossed it):
    // the commitment that Award gave is void.
    // Or our leader awarded the task again without us: it presumed us failed. If we had started,
    // we stop, and say so: the log would otherwise keep us in the task.
    const auto replaced = [&](const Commitment& c) {
      return c.task == t && ((c.auctioneer == from && c.auction == a.auction && !c.started) || c.leader == from);
    };
    if (cur_ && replaced(*cur_) && cur_->started)
      emit({.type = "task_stopped", .task = a.task, .robots = {id()}, .reason = "left out by " + from}, out);
    drop_commitments(replaced);
    std::erase_if(pending_awards_, [&](const auto& p) { return p.first == from && p.second.auction == a.auction; });
    // Awarded elsewhere: our own fresh auction for the same task has lost.
    for (auto& [aid, mine] : auctions_)
      if (mine.task == t && mine.keep.empty() && !mine.awarding) {
        withdraw_auction(aid, "task awarded by " + from, out);
        break;
      }
    return;
  }
  pending_awards_.emplace_back(from, a);
}

void Agent::resolve_awards(Outbox& out) {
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
    if (!ok) declined_[{to, a.auction}] = now_;
    // Declined as the coalition's leader: members that accepted wait on us. If the auctioneer's
    // Cancel misses one, its Ready comes here, and is answered with a Stop (on_ready).
    if (!ok && leader_of(to, a.members) == id())
      if (const int t = beliefs_.task_index(a.task); t >= 0) led_.insert(t);
    send(to, protocol::Reply{a.task, a.auction, to, ok, why}, out);
  };
  // An Award of an auction this robot declined: it was replaced there, so it declines again.
  std::erase_if(pending, [&](const auto& p) {
    if (!declined_.contains({p.first, p.second.auction})) return false;
    reply(p.first, p.second, false, "declined before");
    return true;
  });
  if (pending.empty()) return;
  // Awards for what we already hold (a retransmission, or new members): accept again.
  std::vector<std::pair<std::string, protocol::Award>> fresh;
  for (auto& [from, a] : pending) {
    const int t = beliefs_.task_index(a.task);
    if (auto* c = commitment(t); c && (c->auctioneer == from || c->leader == from)) {
      c->members = a.members;
      if (c->exec) c->exec->set_coalition(a.members);
      reply(from, a, true, "");
      // A member declined and was replaced: the lowest id, hence the leader, may have changed.
      take_leader(*c, leader_of(from, a.members), out);
    } else if (commitment(t)) {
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
    const int t = beliefs_.task_index(a.task);
    for (auto& [aid, mine] : auctions_)
      if (mine.task == t && mine.keep.empty() && !mine.awarding) {
        withdraw_auction(aid, "joined the coalition of " + from, out);
        break;
      }
  }
  // Different-task conflict: several awards at once, only one can be taken — the tie-break rule
  // (GPR by default) decides, the same way on every robot.
  auto claim = [&](const std::pair<std::string, protocol::Award>& p) {
    return AuctionClaim{p.second.task, p.second.reqno, p.second.cost, p.first};
  };
  std::size_t best = 0;
  for (std::size_t i = 1; i < fresh.size(); ++i)
    if (setup_.tie_break ? setup_.tie_break->wins(claim(fresh[i]), claim(fresh[best]))
                         : fresh[i].second.cost < fresh[best].second.cost)
      best = i;
  const bool alone = cur_ && !next_ && alone_short(*cur_, id(), beliefs_.task(cur_->task).reqno);
  const bool can_take = !auctions_.empty() ? false : (!cur_ || (!next_ && cur_->members.size() <= 1));
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    const auto& [from, a] = fresh[i];
    if (i == best && can_take) {
      const int t = beliefs_.task_index(a.task);
      if (alone) {
        // It leaves the task it held alone (its bid was from where it stands): open again.
        const int old = cur_->task;
        emit({.type = "yielded", .task = task(old).id, .robots = {id()}, .for_task = a.task}, out);
        send("", protocol::Stop{task(old).id, {id()}, "left for " + a.task}, out);
        drop_task(old);
        beliefs_.mark_open(old);
      }
      commit(t, from, a.auction, a.members, a.cost, cur_.has_value());
      reply(from, a, true, "");
    } else {
      reply(from, a, false, i == best ? "committed elsewhere" : "lost the tie-break to " + fresh[best].second.task);
    }
  }
}

void Agent::commit(int t, const std::string& auctioneer, std::uint64_t auction, std::vector<std::string> members,
                   double cost, bool as_next) {
  Commitment c;
  c.task = t;
  c.auctioneer = auctioneer;
  c.auction = auction;
  c.since = now_;
  c.leader = leader_of(auctioneer, members);
  if (c.leader == id()) led_.insert(t);
  c.members = std::move(members);
  c.cost = cost;
  const auto& tk = task(t);
  if (const TaskType* type = type_of_[static_cast<std::size_t>(t)]) {
    c.exec = std::make_unique<Executor>(*type, tk, setup_.spec, view_, c.members);
    c.exec->mutable_task().slots = slots(t);
  }
  if (as_next) {
    next_ = std::move(c);
    return;
  }
  cur_ = std::move(c);
  beliefs_.set_commitment(beliefs_.snapshot().self, t);
  dirty_ = true;
}

void Agent::on_reply(const std::string& from, const protocol::Reply& r, Outbox& out) {
  if (r.auctioneer != id()) return;
  const auto it = auctions_.find(r.auction);
  if (it == auctions_.end() || !it->second.awarding) return;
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
    const int ri = beliefs_.robot_index(bidder);
    if (ri >= 0 && beliefs_.alive(ri) && !a.declined.count(bidder) && !contains(a.members, bidder) &&
        std::isfinite(b.cost))
      ranked.emplace_back(b.cost, bidder);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> order;
  for (const auto& [c, b] : ranked) order.push_back(b);
  const auto more = fill(a.task, a.members, order);
  if (!more) {
    cancel_auction(a.id, "could not fill slots (" + from + " declined: " + r.reason + ")", out);
    return;
  }
  a.members.insert(a.members.end(), more->begin(), more->end());
  std::sort(a.members.begin(), a.members.end());
  if (auto* c = commitment(a.task)) c->members = a.members;
  award(a, out);
}

void Agent::on_cancel(const std::string& from, const protocol::Cancel& c, Outbox& out) {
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
  const int t = beliefs_.task_index(c.task);
  if (t < 0) return;
  // Our bid was in the auction that lost: the one that won may still be open for it.
  if (had_bid && !c.reason.starts_with("could not fill")) bid_in_best(t, out);
  // Nobody could staff it just now: everyone waits a heartbeat before trying it again, or all
  // idle robots would re-announce it at once (the same-task conflict rule then picks one, and
  // the others bid in it).
  if (c.reason.starts_with("could not fill")) retry_after_[t] = now_ + setup_.config.heartbeat_period;
  drop_commitments([&](const Commitment& m) { return m.auctioneer == from && m.auction == c.auction && !m.started; });
  const auto& b = beliefs_.task(t);
  const int r = beliefs_.robot_index(from);
  // The coalition in the beliefs came from this auction's Award: the auctioneer's Cancel voids
  // it for every member, whether or not the auctioneer is one of them (issue 4).
  const auto aw = award_of_.find(t);
  const bool from_this_award = aw != award_of_.end() && aw->second == std::pair{from, c.auction};
  const bool from_member = std::find(b.coalition.begin(), b.coalition.end(), r) != b.coalition.end();
  if (b.state() == TaskState::in_execution && (from_this_award || from_member)) {
    if (kept) {
      beliefs_.mark_in_execution(t, *kept, b.precinfo.execution_cost, b.precinfo.estimated_achievement_time);
      beliefs_.set_commitment(beliefs_.snapshot().self, cur_ ? cur_->task : -1);
      // A kept member took the failed re-recruit's members from its Award: back to who stays.
      // Only our own leader's: a member that presumed our leader failed before we did re-recruits
      // without it, and taking its list would drop the leader from ours before we presume it
      // failed, so we never would and would wait on it for good (campaign seed 9, run1972).
      if (auto* mine = commitment(t); mine && contains(*kept, id()) && mine->leader == from) {
        mine->members = *kept;
        if (mine->exec) mine->exec->set_coalition(*kept);
      }
    } else if (!commitment(t)) {
      beliefs_.mark_open(t);
    }
  }
  dirty_ = true;
}

void Agent::take_leader(Commitment& c, const std::string& leader, Outbox& out) {
  if (leader == c.leader) return;
  c.leader = leader;
  if (leader == id()) led_.insert(c.task);
  c.ready.clear();
  if (!c.in_place || c.started) return;
  if (leader == id()) {
    c.ready.insert(id());
    if (&c == &*cur_) maybe_start(out);
  } else {
    send(leader, protocol::Ready{task(c.task).id, leader}, out);
  }
}

void Agent::maybe_start(Outbox& out) {
  if (!cur_ || cur_->leader != id() || cur_->started) return;
  auto& c = *cur_;
  for (const auto& [aid, a] : auctions_)
    if (a.task == c.task) return;  // still recruiting
  if (static_cast<int>(c.members.size()) < beliefs_.task(c.task).reqno) return;
  for (const auto& m : c.members)
    if (!c.ready.count(m)) return;
  c.started = true;
  c.started_at = now_;
  if (c.exec) c.exec->set_in_place(true), c.exec->set_coalition(c.members);
  emit({.type = "task_started", .task = task(c.task).id, .robots = c.members}, out);
  send("", protocol::Start{task(c.task).id, c.members}, out);
  const auto& tk = task(c.task);
  const TaskType* type = type_of_[static_cast<std::size_t>(c.task)];
  const double d = type ? type->estimated_duration(tk, view_) : 0.0;
  beliefs_.mark_in_execution(c.task, c.members, c.cost, now_ + d);
}

void Agent::maybe_achieve(Outbox& out) {
  if (!cur_ || cur_->leader != id() || !cur_->started) return;
  auto& c = *cur_;
  for (const auto& m : c.members)
    if (!c.done.count(m)) return;
  emit({.type = "task_achieved", .task = task(c.task).id, .robots = c.members}, out);
  send("", protocol::Achieved{task(c.task).id, c.members}, out);
  beliefs_.mark_achieved(c.task);
  if (c.exec) beliefs_.snapshot().curcs = c.exec->complete_share();  // its reqcs is spent (docs/dptss.md, capacity)
  drop_task(c.task);  // achieved is final: a queued award for it too goes
}

void Agent::on_ready(const std::string& from, const protocol::Ready& r, Outbox& out) {
  const int t = beliefs_.task_index(r.task);
  if (t < 0 || r.leader != id()) return;
  if (beliefs_.achieved(t)) {
    // Its Achieved was lost to this member, which still waits: tell it again.
    send(from, protocol::Achieved{r.task, {from}}, out);
    return;
  }
  if (!cur_ || cur_->task != t || cur_->leader != id() || !contains(cur_->members, from)) {
    // A member of a coalition this robot no longer leads (its Cancel or Stop was lost, or the
    // coalition went on without it): release it, or it would wait here for good.
    // Only when this robot once led or auctioned the task: otherwise it may just not have
    // heard the Award that names it leader yet (the auctioneer retransmits it).
    if (led_.count(t) && (!commitment(t) || !contains(commitment(t)->members, from)))
      send(from, protocol::Stop{r.task, {from}, "not in the coalition of " + id()}, out);
    return;
  }
  auto& c = *cur_;
  if (c.started) {
    if (r.done) {
      c.done.insert(from);
      maybe_achieve(out);
    } else {
      send(from, protocol::Start{r.task, c.members}, out);  // its Start was lost
    }
    return;
  }
  c.ready.insert(from);
  maybe_start(out);
}

void Agent::on_start(const std::string& from, const protocol::Start& s, const MessageIds& ids) {
  const int t = ids.task;
  if (t < 0) return;
  beliefs_.mark_in_execution(t, ids.members, beliefs_.task(t).precinfo.execution_cost,
                             beliefs_.task(t).precinfo.estimated_achievement_time);
  if (!cur_ || cur_->task != t || cur_->leader != from) return;
  cur_->started = true;
  cur_->started_at = now_;
  cur_->members = s.members;
  if (cur_->exec) cur_->exec->set_in_place(true), cur_->exec->set_coalition(s.members);
}

void Agent::recruit(const std::string& reason, Outbox& out) {
  if (!cur_ || cur_->leader != id()) return;
  for (const auto& [aid, a] : auctions_)
    if (a.task == cur_->task) return;  // already recruiting
  auto& c = *cur_;
  if (c.started) emit({.type = "task_stopped", .task = task(c.task).id, .robots = c.members, .reason = reason}, out);
  c.started = false;
  c.ready.clear();
  c.done.clear();
  if (c.in_place) c.ready.insert(id());
  if (c.exec) c.exec->set_in_place(false);
  open_auction(c.task, c.members, out);
}

template <class Which>
void Agent::drop_commitments(Which which) {
  for (auto* slot : {&cur_, &next_})
    if (*slot && which(**slot)) {
      // Done with that auction: a copy of its Award still in flight (a retransmission, a
      // duplicate) is declined, not taken for a new one (a robot that lost a duplicate-execution
      // conflict took the task up again at each copy and went on after it was achieved).
      if ((*slot)->auctioneer != id()) declined_[{(*slot)->auctioneer, (*slot)->auction}] = now_;
      if (slot == &cur_) beliefs_.set_commitment(beliefs_.snapshot().self, -1);
      slot->reset();
    }
  if (!cur_ && next_) {
    cur_ = std::move(next_);
    next_.reset();
    beliefs_.set_commitment(beliefs_.snapshot().self, cur_->task);
  }
}

void Agent::finish_current(Outbox& out) {
  if (!cur_) return;
  const Commitment* current = &*cur_;
  drop_commitments([current](const Commitment& c) { return &c == current; });
  dirty_ = true;
  (void)out;
}

void Agent::drop_task(int t) {
  drop_commitments([t](const Commitment& c) { return c.task == t; });
  for (auto it = auctions_.begin(); it != auctions_.end();)
    it = it->second.task == t ? auctions_.erase(it) : std::next(it);
  dirty_ = true;
}

void Agent::on_achieved(int t) {
  if (t < 0) return;
  // A member's share ends with its coalition's task: its reqcs is spent.
  if (cur_ && cur_->exec && cur_->started && cur_->task == t) beliefs_.snapshot().curcs = cur_->exec->complete_share();
  beliefs_.mark_achieved(t);
  drop_task(t);
}

void Agent::on_stop(const std::string& from, const protocol::Stop& s) {
  const int t = beliefs_.task_index(s.task);
  if (t < 0) return;
  if (auto* c = commitment(t); c && c->leader == from) {
    drop_task(t);
    beliefs_.mark_open(t);
    return;
  }
  const auto& b = beliefs_.task(t);
  const int r = beliefs_.robot_index(from);
  if (std::find(b.coalition.begin(), b.coalition.end(), r) != b.coalition.end() && !commitment(t))
    beliefs_.mark_open(t);
  dirty_ = true;
}

void Agent::on_failed(const std::string& from, const protocol::Failed& f) {
  if (const int t = beliefs_.task_index(f.task); t >= 0) beliefs_.forget_saved(t, now_);  // not resumed
  on_stop(from, protocol::Stop{f.task, f.members, f.reason});
}

void Agent::on_reqno(const std::string& from, const protocol::ReqnoChange& r, Outbox& out) {
  (void)from;
  const int t = beliefs_.task_index(r.task);
  if (t < 0 || r.reqno <= beliefs_.task(t).reqno) return;
  beliefs_.task(t).reqno = r.reqno;
  dirty_ = true;
  if (auto* c = commitment(t)) {
    if (c->exec) c->exec->mutable_task().slots = slots(t);
    if (c == &*cur_ && c->leader == id()) recruit("reqno increased", out);
  }
}

void Agent::on_yield(const std::string& from, const protocol::Yield& y, Outbox& out) {
  const int t = beliefs_.task_index(y.task);
  if (t < 0) return;
  if (auto* c = commitment(t); c && contains(c->members, from)) lost_member(from, out);
  dirty_ = true;
}

}  // namespace demir::agent
