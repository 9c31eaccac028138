// Precaution routines (Sec. IV-C, after DEMiR-CF): heartbeats carrying beliefs, failure
// presumption after silence, coalition repair, duplicate-execution resolution, retransmission.
#include <demir/agent/agent.hpp>

#include <algorithm>
#include <cmath>

namespace demir::agent {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
  // Member lists are sorted (a Commitment's, so a Status's): a binary search finds a member in
  // log n comparisons; only a miss scans, since a list from elsewhere need not be sorted. Every
  // robot checks every executing robot's status this way.
  return std::binary_search(v.begin(), v.end(), s) || std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

void Agent::note_commitment() {
  // Called after every message round: compared in place, copied only when it changed.
  static const std::vector<std::string> nobody;
  const int t = cur_ ? cur_->task : -1;
  const bool started = cur_ && cur_->started;
  const int reqno = cur_ ? beliefs_.task(cur_->task).reqno : 0;
  const auto& members = cur_ ? cur_->members : nobody;
  const auto& k = status_key_;
  if (k.task == t && k.started == started && k.reqno == reqno && k.members == members) return;
  status_key_ = {t, started, reqno, members};
  status_due_ = true;
}

// Delta statuses: a Status goes out at a heartbeat only when the commitment changed since the
// last one (task, started, reqno, coalition), when a robot presumed failed was heard again, or
// as a keepalive when this robot has broadcast nothing for a third of failure_timeout (any
// message proves it alive, and a third lets one keepalive be lost without a false presumption).
// A robot idle or busy without change costs the team nothing between keepalives: with periodic
// statuses every robot reached every other one each heartbeat, n^2 deliveries a period.
void Agent::heartbeat(Outbox& out) {
  next_heartbeat_ = now_ + setup_.config.heartbeat_period;
  note_commitment();
  if (periodic_status_ || status_due_ || now_ - last_broadcast_ >= keepalive_period() - 1e-9) {
    status_due_ = false;
    protocol::Status s = own_status();
    // Its own state counts too: it may take the task up again itself (docs/allocation.md, Resuming).
    if (cur_ && cur_->started) beliefs_.keep_saved(cur_->task, s.tasks.front().saved, id(), now_);
    // The achieved list: what was learned since the last status, and all of it at least every
    // failure_timeout, so a robot that missed one learns the rest in that time (they are also
    // announced one by one, by Achieved). Periodic statuses keep sending all of it.
    const auto& order = beliefs_.achieved_in_order();
    const bool whole = periodic_status_ || now_ - achieved_whole_at_ >= setup_.config.failure_timeout - 1e-9;
    // What was learned within the last failure_timeout rides along in every status too: the one
    // status that carried a new entry may be lost, and the robot that missed it would do the
    // task again before the whole list came (campaign run6463, 17 % loss).
    const std::size_t recent = beliefs_.achieved_since(now_ - setup_.config.failure_timeout);
    const std::size_t from = whole ? 0 : std::min({achieved_sent_, order.size(), recent});
    for (std::size_t i = from; i < order.size(); ++i) s.achieved.push_back(task(order[i]).id);
    s.achieved_from = static_cast<std::uint32_t>(from);
    achieved_sent_ = order.size();
    if (whole) achieved_whole_at_ = now_;
    send("", std::move(s), out);
  }
  // An auction heard long ago whose end never reached us (lost, or a withdrawn loser that told
  // only its bidders) is forgotten; its task may be auctioned again, so decide again.
  if (std::erase_if(heard_, [&](const auto& kv) { return now_ - kv.second.heard_at > setup_.config.failure_timeout; }))
    dirty_ = true;
  std::erase_if(declined_, [&](const auto& kv) { return now_ - kv.second > setup_.config.failure_timeout; });

  forget_abandoned();
  // Retransmissions: awards not yet answered, and Ready not yet followed by Start. Receivers
  // treat repeats idempotently, so a lost message costs one heartbeat period.
  for (auto& [aid, a] : auctions_) {
    if (!a.awarding) continue;
    double cost = a.own_cost;
    for (const auto& m : a.members)
      if (const auto b = a.bids.find(m); b != a.bids.end()) cost = std::max(cost, b->second.cost);
    send("", protocol::Award{task(a.task).id, aid, a.members, cost, a.reqno}, out);
  }
  repeat_announces(out);
  if (cur_ && !cur_->started && cur_->in_place && cur_->leader != id())
    send(cur_->leader, protocol::Ready{task(cur_->task).id, cur_->leader}, out);
  // A member whose share is done waits for the leader's Achieved: it says so again.
  if (cur_ && cur_->started && cur_->done_sent && cur_->leader != id())
    send(cur_->leader, protocol::Ready{task(cur_->task).id, cur_->leader, true}, out);
  give_up_staging(out);
  // A coalition short of members (a failed re-recruit, or staged) tries again.
  if (cur_ && cur_->leader == id() && static_cast<int>(cur_->members.size()) < beliefs_.task(cur_->task).reqno) {
    const auto r = retry_after_.find(cur_->task);
    if (r == retry_after_.end() || now_ >= r->second) recruit("understaffed", out);
  }
}

// Over a radio that delays (a real one, which also loses), every heartbeat: the failure
// detector's estimate of the loss needs the samples, and a third of the timeout would leave room
// for two lost keepalives only (docs/allocation.md, Timing).
double Agent::keepalive_period() const {
  if (setup_.config.periodic_statuses || setup_.delivery_delay > 0) return setup_.config.heartbeat_period;
  return std::max(setup_.config.heartbeat_period, setup_.config.failure_timeout / 3.0);
}

// A coalition believed to execute a task whose members all say, in statuses sent a round trip
// after that belief was formed, that they are elsewhere: its end never reached us (a Cancel or
// Stop lost, or one it never sent). Without this, a lost Cancel of an award left the task
// "in execution" here for good, and a task only this robot's kind can do was never auctioned
// again (a 30 %-loss j301_1 run stalled at 29 of 30 tasks).
void Agent::forget_abandoned() {
  const auto& snap = beliefs_.snapshot();
  for (std::size_t i = 0; i < snap.tasks.size(); ++i) {
    const int t = static_cast<int>(i);
    const auto& b = snap.tasks[i];
    if (b.state() != TaskState::in_execution || commitment(t)) continue;
    const double after = beliefs_.coalition_time(t) + round_trip();
    std::vector<int> left;
    // Ourselves too: we hold no commitment to it (a status of another member named us first).
    for (const int r : b.coalition)
      if (r == snap.self || (beliefs_.news(r).status_time > after && snap.robots[static_cast<std::size_t>(r)].task != t))
        left.push_back(r);
    for (const int r : left) beliefs_.mark_left(r, t);
    if (!left.empty()) dirty_ = true;
  }
}

protocol::Status Agent::own_status() const {
  protocol::Status s;
  s.x = state_.pose.position.x(), s.y = state_.pose.position.y(), s.heading = state_.pose.heading;
  s.achieved_from = static_cast<std::uint32_t>(beliefs_.achieved_in_order().size());  // an empty window
  if (cur_) {
    s.task = task(cur_->task).id;
    s.executing = cur_->started;
    const auto& b = beliefs_.task(cur_->task);
    s.tasks.push_back({s.task, static_cast<int>(TaskState::in_execution), b.precinfo.estimated_achievement_time,
                       cur_->cost, b.reqno, cur_->members, cur_->exec ? cur_->exec->save() : std::string()});
  }
  return s;
}

void Agent::check_timeouts(Outbox& out) {
  // Heard times only grow, so nobody can time out before the earliest one found last time plus
  // the shortest timeout: until then the scan (every robot, every tick, by every robot) is skipped.
  if (now_ - silent_since_ <= detector_.min_timeout()) return;
  const auto& robots = beliefs_.snapshot().robots;
  silent_since_ = now_;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int r = static_cast<int>(i);
    if (r == beliefs_.snapshot().self || !robots[i].alive) continue;
    auto& n = beliefs_.news(r);
    if (now_ - n.last_heard <= detector_.timeout(r)) {
      silent_since_ = std::min(silent_since_, n.last_heard);
      continue;
    }
    n.presumed_failed = true;
    const std::string who = robots[i].id;
    emit({.type = "robot_presumed_failed", .robots = {who}, .by = id()}, out);
    beliefs_.mark_failed(r);
    dirty_ = true;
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
      if (a.awarding && contains(a.members, who)) a.accepted.erase(who), unanswered.push_back(aid);
    }
    for (auto aid : unanswered)
      on_reply(who, protocol::Reply{task(auctions_.at(aid).task).id, aid, id(), false, "presumed failed"}, out);
    lost_member(who, out);
  }
}

void Agent::lost_member(const std::string& robot, Outbox& out) {
  for (auto* slot : {&cur_, &next_}) {
    auto& opt = *slot;
    if (!opt || !contains(opt->members, robot)) continue;
    auto& c = *opt;
    // Its lost leader may have started without our hearing the Start (lost): it starts once every
    // member is ready, so it may have as soon as our Ready went out (campaign seed 9, run2423).
    const bool was_started = c.started || (c.leader == robot && c.in_place);
    const auto before = c.members;
    c.members.erase(std::find(c.members.begin(), c.members.end(), robot));
    c.ready.erase(robot);
    if (c.leader == robot || c.auctioneer == robot) {
      // The lowest remaining id takes over, so every member picks the same new leader.
      c.leader = *std::min_element(c.members.begin(), c.members.end());
      c.auctioneer = c.leader;
      if (c.leader == id()) led_.insert(c.task);
      if (c.leader == id() && c.in_place) c.ready.insert(id());  // it counts itself once it leads
    }
    if (c.exec) c.exec->set_coalition(c.members);
    if (c.leader != id()) continue;
    if (slot == &next_) continue;  // repaired when it becomes current
    if (was_started) {
      emit({.type = "task_stopped", .task = task(c.task).id, .robots = before, .reason = "member lost: " + robot}, out);
      c.started = false;
      c.done.clear();
    }
    if (static_cast<int>(c.members.size()) >= beliefs_.task(c.task).reqno) {
      // Enough left (it had an extra member): carry on with who remains.
      beliefs_.mark_in_execution(c.task, c.members, c.cost, beliefs_.task(c.task).precinfo.estimated_achievement_time);
      for (const auto& m : c.members)
        if (m != id()) c.ready.erase(m);
      if (c.exec) c.exec->set_in_place(false);
      open_auction(c.task, c.members, out);  // a regather with nobody new needed closes at once
      continue;
    }
    recruit("member lost: " + robot, out);
  }
}

void Agent::on_status(const std::string& from, double sent, const protocol::Status& s, const MessageIds& ids,
                      Outbox& out) {
  auto& n = beliefs_.news(ids.sender);
  // The list is a window, starting at achieved_from, of an order that only grows (docs/protocol.md,
  // Status): apply what follows the part applied before, or all of the window when it does not
  // continue that part (a gap: a missed status; reordered; a restarted sender). Marking a task
  // achieved is final and idempotent, so any entry may be applied any number of times.
  const auto& done = ids.achieved;  // task indices of s.achieved
  const std::size_t at = s.achieved_from, end = at + done.size();
  std::size_t first = 0;
  if (n.achieved_last >= 0 && n.achieved_applied > at && n.achieved_applied <= end &&
      done[n.achieved_applied - 1 - at] == n.achieved_last)
    first = n.achieved_applied - at;
  for (std::size_t i = first; i < done.size(); ++i)
    if (const int t = done[i]; t >= 0 && beliefs_.mark_achieved(t)) drop_task(t), dirty_ = true;
  // The applied part grows only when the window continues it.
  if (!done.empty() && at <= n.achieved_applied && end >= n.achieved_applied)
    n.achieved_applied = static_cast<std::uint32_t>(end), n.achieved_last = done.back();
  if (sent < n.status_time) return;  // reordered: an older status than one already applied
  n.status_time = sent;
  n.position = {s.x, s.y};
  n.known_position = true;
  n.executing = s.executing;
  const int t = ids.task;
  auto& rb = beliefs_.snapshot().robots[static_cast<std::size_t>(ids.sender)];
  if (rb.task != t) rb.task = t, dirty_ = true;
  const auto member = [&](int r) { return std::binary_search(ids.members.begin(), ids.members.end(), r); };
  // A member that said it was in place with us now says it is elsewhere, or in a coalition of
  // our task without us: it left (it presumed us failed, or what ended its part reached it and
  // not us). Its status was sent after its Ready (one sender's order is kept), so it is not
  // stale. Or a member says it is idle after it accepted our award (the auction formed here), or
  // long after we committed (another's auction: its Award is retransmitted each heartbeat, so by
  // then the member had it): it dropped out before it was ever ready (an idle robot holds no
  // later commitment either). Without it the coalition is short: regather, as for a lost member.
  if (cur_ && cur_->leader == id() && contains(cur_->members, from) && !(t == cur_->task && member(beliefs_.snapshot().self))) {
    const double idle_after = std::isfinite(cur_->formed_at) ? cur_->formed_at + round_trip()
                                                             : cur_->since + round_trip() + detector_.timeout(ids.sender);
    // Or, after it accepted our award here, it says it holds our task in a coalition without us:
    // it presumed us failed and leads its own, which never sends us its Ready; each would wait on
    // the other for good (campaign seed 1, run1158: 15 % loss, time limit).
    const bool split = t == cur_->task && std::isfinite(cur_->formed_at) && sent > cur_->formed_at;
    if (cur_->ready.count(from) || split || (t < 0 && sent > idle_after)) lost_member(from, out);
  }
  if (t < 0 || beliefs_.achieved(t) || ids.info < 0) return;
  const protocol::TaskInfo* info = &s.tasks[static_cast<std::size_t>(ids.info)];
  // Resuming (docs/allocation.md): only a state from a member of a coalition that has started.
  if (s.executing && member(ids.sender)) beliefs_.keep_saved(t, info->saved, from, sent);
  if (info->reqno > beliefs_.task(t).reqno) beliefs_.task(t).reqno = info->reqno, dirty_ = true;
  // Two coalitions holding the same task (a partition let both form): the cheaper goes on
  // (equal: the one with the lower lowest member id), whether they have started or not yet.
  if (cur_ && cur_->task == t && !contains(cur_->members, from) && !member(beliefs_.snapshot().self) &&
      !info->members.empty() && cur_->leader == id()) {
    const auto theirs = *std::min_element(info->members.begin(), info->members.end());
    const auto mine = *std::min_element(cur_->members.begin(), cur_->members.end());
    const bool we_lose = info->cost < cur_->cost || (info->cost == cur_->cost && theirs < mine);
    if (we_lose) {
      const auto members = cur_->members;
      if (cur_->started)
        emit({.type = "task_stopped", .task = s.task, .robots = members, .reason = "duplicate execution: " + from}, out);
      send("", protocol::Stop{s.task, members, "duplicate execution"}, out);
      drop_task(t);
      beliefs_.mark_in_execution(t, info->members, info->cost, info->eta);
    }
    return;
  }
  // Our fresh auction for a task someone already executes: withdraw it.
  for (auto& [aid, a] : auctions_)
    if (a.task == t && a.keep.empty() && !a.awarding && s.executing) {
      withdraw_auction(aid, "already in execution by " + from, out);
      break;
    }
  if (beliefs_.task(t).state() == TaskState::open && !commitment(t)) {
    beliefs_.mark_in_execution(t, ids.members, info->cost, info->eta);
    dirty_ = true;
  }
}

}  // namespace demir::agent
