// Membership and precaution routines (Sec. IV-C, after DEMiR-CF): heartbeats carrying beliefs,
// failure presumption after silence, readmission, coalition upkeep and repair, takeovers,
// duplicate-execution resolution, retransmission of Ready.
#include "membership.hpp"

#include "negotiator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace demir::agent {

namespace {
bool contains(const std::vector<std::string>& v, const std::string& s) {
  // Member lists are sorted (a Commitment's, so a Status's): a binary search finds a member in
  // log n comparisons; only a miss scans, since a list from elsewhere need not be sorted. Every
  // robot checks every executing robot's status this way.
  return std::binary_search(v.begin(), v.end(), s) || std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

// Traffic rule (docs/allocation.md): delta statuses by default; periodic ones stay available
// for comparison.
Membership::Membership(Context& c) : c_(c), periodic_status_(c.setup.config.periodic_statuses) {}

void Membership::heartbeat_if_due(Outbox& out) {
  if (c_.now >= next_heartbeat_) heartbeat(out);
}

void Membership::note_commitment() {
  // Called after every message round: compared in place, copied only when it changed.
  static const std::vector<std::string> nobody;
  const int t = c_.cur ? c_.cur->task : -1;
  const bool started = c_.cur && c_.cur->started;
  const int reqno = c_.cur ? c_.beliefs.task(c_.cur->task).reqno : 0;
  const auto& members = c_.cur ? c_.cur->members : nobody;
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
void Membership::heartbeat(Outbox& out) {
  next_heartbeat_ = c_.now + c_.setup.config.heartbeat_period;
  note_commitment();
  if (periodic_status_ || status_due_ || c_.now - c_.last_broadcast >= c_.keepalive_period() - 1e-9) {
    status_due_ = false;
    protocol::Status s = own_status();
    // Its own state counts too: it may take the task up again itself (docs/allocation.md, Resuming).
    if (c_.cur && c_.cur->started) c_.beliefs.keep_saved(c_.cur->task, s.tasks.front().saved, c_.id(), c_.now);
    // The achieved list: what was learned since the last status, and all of it at least every
    // failure_timeout, so a robot that missed one learns the rest in that time (they are also
    // announced one by one, by Achieved). Periodic statuses keep sending all of it.
    const auto& order = c_.beliefs.achieved_in_order();
    const bool whole = periodic_status_ || c_.now - achieved_whole_at_ >= c_.setup.config.failure_timeout - 1e-9;
    // What was learned within the last failure_timeout rides along in every status too: the one
    // status that carried a new entry may be lost, and the robot that missed it would do the
    // task again before the whole list came (campaign run6463, 17 % loss).
    const std::size_t recent = c_.beliefs.achieved_since(c_.now - c_.setup.config.failure_timeout);
    const std::size_t from = whole ? 0 : std::min({achieved_sent_, order.size(), recent});
    for (std::size_t i = from; i < order.size(); ++i) s.achieved.push_back(c_.task(order[i]).id);
    s.achieved_from = static_cast<std::uint32_t>(from);
    achieved_sent_ = order.size();
    if (whole) achieved_whole_at_ = c_.now;
    c_.send("", std::move(s), out);
  }
  // An auction heard long ago whose end never reached us (lost, or a withdrawn loser that told
  // only its bidders) is forgotten; its task may be auctioned again, so decide again.
  negotiator_->forget_stale();
  std::erase_if(c_.declined, [&](const auto& kv) { return c_.now - kv.second > c_.setup.config.failure_timeout; });

  forget_abandoned();
  // Retransmissions: awards not yet answered, and Ready not yet followed by Start. Receivers
  // treat repeats idempotently, so a lost message costs one heartbeat period.
  negotiator_->retransmit(out);
  if (c_.cur && !c_.cur->started && c_.cur->in_place && c_.cur->leader != c_.id())
    c_.send(c_.cur->leader, protocol::Ready{c_.task(c_.cur->task).id, c_.cur->leader}, out);
  // A member whose share is done waits for the leader's Achieved: it says so again.
  if (c_.cur && c_.cur->started && c_.cur->done_sent && c_.cur->leader != c_.id())
    c_.send(c_.cur->leader, protocol::Ready{c_.task(c_.cur->task).id, c_.cur->leader, true}, out);
  negotiator_->give_up_staging(out);
  // A coalition short of members (a failed re-recruit, or staged) tries again.
  if (c_.cur && c_.cur->leader == c_.id() && static_cast<int>(c_.cur->members.size()) < c_.beliefs.task(c_.cur->task).reqno) {
    const auto r = c_.retry_after.find(c_.cur->task);
    if (r == c_.retry_after.end() || c_.now >= r->second) recruit("understaffed", out);
  }
}

// A coalition believed to execute a task whose members all say, in statuses sent a round trip
// after that belief was formed, that they are elsewhere: its end never reached us (a Cancel or
// Stop lost, or one it never sent). Without this, a lost Cancel of an award left the task
// "in execution" here for good, and a task only this robot's kind can do was never auctioned
// again (a 30 %-loss j301_1 run stalled at 29 of 30 tasks).
void Membership::forget_abandoned() {
  const auto& snap = c_.beliefs.snapshot();
  for (std::size_t i = 0; i < snap.tasks.size(); ++i) {
    const int t = static_cast<int>(i);
    const auto& b = snap.tasks[i];
    if (b.state() != TaskState::in_execution || c_.commitment(t)) continue;
    const double after = c_.beliefs.coalition_time(t) + c_.round_trip();
    std::vector<int> left;
    // Ourselves too: we hold no commitment to it (a status of another member named us first).
    for (const int r : b.coalition)
      if (r == snap.self || (c_.beliefs.news(r).status_time > after && snap.robots[static_cast<std::size_t>(r)].task != t))
        left.push_back(r);
    for (const int r : left) c_.beliefs.mark_left(r, t);
    if (!left.empty()) c_.dirty = true;
  }
}

protocol::Status Membership::own_status() const {
  protocol::Status s;
  s.x = c_.state.pose.position.x(), s.y = c_.state.pose.position.y(), s.heading = c_.state.pose.heading;
  s.achieved_from = static_cast<std::uint32_t>(c_.beliefs.achieved_in_order().size());  // an empty window
  if (c_.cur) {
    s.task = c_.task(c_.cur->task).id;
    s.executing = c_.cur->started;
    const auto& b = c_.beliefs.task(c_.cur->task);
    s.tasks.push_back({s.task, static_cast<int>(TaskState::in_execution), b.precinfo.estimated_achievement_time,
                       c_.cur->cost, b.reqno, c_.cur->members, c_.cur->exec ? c_.cur->exec->save() : std::string()});
  }
  return s;
}

void Membership::check_timeouts(Outbox& out) {
  // Heard times only grow, so nobody can time out before the earliest one found last time plus
  // the shortest timeout: until then the scan (every robot, every tick, by every robot) is skipped.
  if (c_.now - silent_since_ <= c_.detector.min_timeout()) return;
  const auto& robots = c_.beliefs.snapshot().robots;
  silent_since_ = c_.now;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int r = static_cast<int>(i);
    if (r == c_.beliefs.snapshot().self || !robots[i].alive) continue;
    auto& n = c_.beliefs.news(r);
    if (c_.now - n.last_heard <= c_.detector.timeout(r)) {
      silent_since_ = std::min(silent_since_, n.last_heard);
      continue;
    }
    n.presumed_failed = true;
    const std::string who = robots[i].id;
    c_.emit({.type = "robot_presumed_failed", .robots = {who}, .by = c_.id()}, out);
    c_.beliefs.mark_failed(r);
    c_.dirty = true;
    negotiator_->presumed_failed(who, out);
    lost_member(who, out);
  }
}

void Membership::lost_member(const std::string& robot, Outbox& out) {
  for (auto* slot : {&c_.cur, &c_.next}) {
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
      if (c.leader == c_.id()) c_.led.insert(c.task);
      if (c.leader == c_.id() && c.in_place) c.ready.insert(c_.id());  // it counts itself once it leads
    }
    if (c.exec) c.exec->set_coalition(c.members);
    if (c.leader != c_.id()) continue;
    if (slot == &c_.next) continue;  // repaired when it becomes current
    if (was_started) {
      c_.emit({.type = "task_stopped", .task = c_.task(c.task).id, .robots = before, .reason = "member lost: " + robot}, out);
      c.started = false;
      c.done.clear();
    }
    if (static_cast<int>(c.members.size()) >= c_.beliefs.task(c.task).reqno) {
      // Enough left (it had an extra member): carry on with who remains.
      c_.beliefs.mark_in_execution(c.task, c.members, c.cost, c_.beliefs.task(c.task).precinfo.estimated_achievement_time);
      for (const auto& m : c.members)
        if (m != c_.id()) c.ready.erase(m);
      if (c.exec) c.exec->set_in_place(false);
      negotiator_->open_auction(c.task, c.members, out);  // a regather with nobody new needed closes at once
      continue;
    }
    recruit("member lost: " + robot, out);
  }
}

// The member's side of the rule above: our leader says, a while after we committed, that it
// holds nothing or is in a coalition of another task: it left ours without our hearing it, and
// would never say Start. Campaign seed 1, run7146 (10 % loss): the auctioneer (not a member)
// replaced a member that declined, the re-sent Award naming the new leader never reached it, so
// it took the decliner for its leader, was released by that one's Stop and went on to another
// task; the member that had the re-sent Award waited on it until the time limit. A leader on a
// solo task may hold ours queued, unseen in its status: only another coalition counts.
bool Membership::leader_left(int leader, double sent, int t, std::size_t members) const {
  if (!c_.cur || c_.cur->leader == c_.id() || c_.beliefs.robot_id(leader) != c_.cur->leader) return false;
  if (!(t < 0 || (t != c_.cur->task && members > 1))) return false;
  return sent > c_.cur->since + c_.round_trip() + c_.detector.timeout(leader);
}

void Membership::on_status(const std::string& from, double sent, const protocol::Status& s, const MessageIds& ids,
                      Outbox& out) {
  auto& n = c_.beliefs.news(ids.sender);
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
    if (const int t = done[i]; t >= 0 && c_.beliefs.mark_achieved(t)) negotiator_->drop_task(t), c_.dirty = true;
  // The applied part grows only when the window continues it.
  if (!done.empty() && at <= n.achieved_applied && end >= n.achieved_applied)
    n.achieved_applied = static_cast<std::uint32_t>(end), n.achieved_last = done.back();
  if (sent < n.status_time) return;  // reordered: an older status than one already applied
  n.status_time = sent;
  n.position = {s.x, s.y};
  n.known_position = true;
  n.executing = s.executing;
  const int t = ids.task;
  auto& rb = c_.beliefs.snapshot().robots[static_cast<std::size_t>(ids.sender)];
  if (rb.task != t) rb.task = t, c_.dirty = true;
  const auto member = [&](int r) { return std::binary_search(ids.members.begin(), ids.members.end(), r); };
  // A member that said it was in place with us now says it is elsewhere, or in a coalition of
  // our task without us: it left (it presumed us failed, or what ended its part reached it and
  // not us). Its status was sent after its Ready (one sender's order is kept), so it is not
  // stale. Or a member says it is idle after it accepted our award (the auction formed here), or
  // long after we committed (another's auction: its Award is retransmitted each heartbeat, so by
  // then the member had it): it dropped out before it was ever ready (an idle robot holds no
  // later commitment either). Without it the coalition is short: regather, as for a lost member.
  if (c_.cur && c_.cur->leader == c_.id() && contains(c_.cur->members, from) && !(t == c_.cur->task && member(c_.beliefs.snapshot().self))) {
    const double idle_after = std::isfinite(c_.cur->formed_at) ? c_.cur->formed_at + c_.round_trip()
                                                             : c_.cur->since + c_.round_trip() + c_.detector.timeout(ids.sender);
    // Or, after it accepted our award here, it says it holds our task in a coalition without us:
    // it presumed us failed and leads its own, which never sends us its Ready; each would wait on
    // the other for good (campaign seed 1, run1158: 15 % loss, time limit).
    const bool split = t == c_.cur->task && std::isfinite(c_.cur->formed_at) && sent > c_.cur->formed_at;
    if (c_.cur->ready.count(from) || split || (t < 0 && sent > idle_after)) lost_member(from, out);
  }
  if (leader_left(ids.sender, sent, t, ids.members.size())) lost_member(from, out);
  if (t < 0 || c_.beliefs.achieved(t) || ids.info < 0) return;
  const protocol::TaskInfo* info = &s.tasks[static_cast<std::size_t>(ids.info)];
  // Resuming (docs/allocation.md): only a state from a member of a coalition that has started.
  if (s.executing && member(ids.sender)) c_.beliefs.keep_saved(t, info->saved, from, sent);
  if (info->reqno > c_.beliefs.task(t).reqno) c_.beliefs.task(t).reqno = info->reqno, c_.dirty = true;
  // Two coalitions holding the same task (a partition let both form): the cheaper goes on
  // (equal: the one with the lower lowest member id), whether they have started or not yet.
  if (c_.cur && c_.cur->task == t && !contains(c_.cur->members, from) && !member(c_.beliefs.snapshot().self) &&
      !info->members.empty() && c_.cur->leader == c_.id()) {
    const auto theirs = *std::min_element(info->members.begin(), info->members.end());
    const auto mine = *std::min_element(c_.cur->members.begin(), c_.cur->members.end());
    const bool we_lose = info->cost < c_.cur->cost || (info->cost == c_.cur->cost && theirs < mine);
    if (we_lose) {
      const auto members = c_.cur->members;
      if (c_.cur->started)
        c_.emit({.type = "task_stopped", .task = s.task, .robots = members, .reason = "duplicate execution: " + from}, out);
      c_.send("", protocol::Stop{s.task, members, "duplicate execution"}, out);
      negotiator_->drop_task(t);
      c_.beliefs.mark_in_execution(t, info->members, info->cost, info->eta);
    }
    return;
  }
  // Our fresh auction for a task someone already executes: withdraw it.
  if (s.executing) negotiator_->withdraw_fresh(t, "already in execution by " + from, out);
  if (c_.beliefs.task(t).state() == TaskState::open && !c_.commitment(t)) {
    c_.beliefs.mark_in_execution(t, ids.members, info->cost, info->eta);
    c_.dirty = true;
  }
}

void Membership::take_leader(Commitment& c, const std::string& leader, Outbox& out) {
  if (leader == c.leader) return;
  c.leader = leader;
  if (leader == c_.id()) c_.led.insert(c.task);
  c.ready.clear();
  if (!c.in_place || c.started) return;
  if (leader == c_.id()) {
    c.ready.insert(c_.id());
    if (&c == &*c_.cur) maybe_start(out);
  } else {
    c_.send(leader, protocol::Ready{c_.task(c.task).id, leader}, out);
  }
}

void Membership::maybe_start(Outbox& out) {
  if (!c_.cur || c_.cur->leader != c_.id() || c_.cur->started) return;
  auto& c = *c_.cur;
  if (negotiator_->recruiting(c.task)) return;
  if (static_cast<int>(c.members.size()) < c_.beliefs.task(c.task).reqno) return;
  for (const auto& m : c.members)
    if (!c.ready.count(m)) return;
  c.started = true;
  c.started_at = c_.now;
  if (c.exec) c.exec->set_in_place(true), c.exec->set_coalition(c.members);
  c_.emit({.type = "task_started", .task = c_.task(c.task).id, .robots = c.members}, out);
  c_.send("", protocol::Start{c_.task(c.task).id, c.members}, out);
  const auto& tk = c_.task(c.task);
  const TaskType* type = c_.type_of[static_cast<std::size_t>(c.task)];
  const double d = type ? type->estimated_duration(tk, c_.view) : 0.0;
  c_.beliefs.mark_in_execution(c.task, c.members, c.cost, c_.now + d);
}

void Membership::maybe_achieve(Outbox& out) {
  if (!c_.cur || c_.cur->leader != c_.id() || !c_.cur->started) return;
  auto& c = *c_.cur;
  for (const auto& m : c.members)
    if (!c.done.count(m)) return;
  c_.emit({.type = "task_achieved", .task = c_.task(c.task).id, .robots = c.members}, out);
  c_.send("", protocol::Achieved{c_.task(c.task).id, c.members}, out);
  c_.beliefs.mark_achieved(c.task);
  if (c.exec) c_.beliefs.snapshot().curcs = c.exec->complete_share();  // its reqcs is spent (docs/dptss.md, capacity)
  negotiator_->drop_task(c.task);  // achieved is final: a queued award for it too goes
}

void Membership::on_ready(const std::string& from, const protocol::Ready& r, Outbox& out) {
  const int t = c_.beliefs.task_index(r.task);
  if (t < 0 || r.leader != c_.id()) return;
  if (c_.beliefs.achieved(t)) {
    // Its Achieved was lost to this member, which still waits: tell it again.
    c_.send(from, protocol::Achieved{r.task, {from}}, out);
    return;
  }
  if (!c_.cur || c_.cur->task != t || c_.cur->leader != c_.id() || !contains(c_.cur->members, from)) {
    // A member of a coalition this robot no longer leads (its Cancel or Stop was lost, or the
    // coalition went on without it): release it, or it would wait here for good.
    // Only when this robot once led or auctioned the task: otherwise it may just not have
    // heard the Award that names it leader yet (the auctioneer retransmits it).
    if (c_.led.count(t) && (!c_.commitment(t) || !contains(c_.commitment(t)->members, from)))
      c_.send(from, protocol::Stop{r.task, {from}, "not in the coalition of " + c_.id()}, out);
    return;
  }
  auto& c = *c_.cur;
  if (c.started) {
    if (r.done) {
      c.done.insert(from);
      maybe_achieve(out);
    } else {
      c_.send(from, protocol::Start{r.task, c.members}, out);  // its Start was lost
    }
    return;
  }
  c.ready.insert(from);
  maybe_start(out);
}

void Membership::on_start(const std::string& from, const protocol::Start& s, const MessageIds& ids) {
  const int t = ids.task;
  if (t < 0) return;
  c_.beliefs.mark_in_execution(t, ids.members, c_.beliefs.task(t).precinfo.execution_cost,
                             c_.beliefs.task(t).precinfo.estimated_achievement_time);
  if (!c_.cur || c_.cur->task != t || c_.cur->leader != from) return;
  c_.cur->started = true;
  c_.cur->started_at = c_.now;
  c_.cur->members = s.members;
  if (c_.cur->exec) c_.cur->exec->set_in_place(true), c_.cur->exec->set_coalition(s.members);
}

void Membership::recruit(const std::string& reason, Outbox& out) {
  if (!c_.cur || c_.cur->leader != c_.id()) return;
  if (negotiator_->recruiting(c_.cur->task)) return;  // already recruiting
  auto& c = *c_.cur;
  if (c.started) c_.emit({.type = "task_stopped", .task = c_.task(c.task).id, .robots = c.members, .reason = reason}, out);
  c.started = false;
  c.ready.clear();
  c.done.clear();
  if (c.in_place) c.ready.insert(c_.id());
  if (c.exec) c.exec->set_in_place(false);
  negotiator_->open_auction(c.task, c.members, out);
}

void Membership::on_achieved(int t) {
  if (t < 0) return;
  // A member's share ends with its coalition's task: its reqcs is spent.
  if (c_.cur && c_.cur->exec && c_.cur->started && c_.cur->task == t) c_.beliefs.snapshot().curcs = c_.cur->exec->complete_share();
  c_.beliefs.mark_achieved(t);
  negotiator_->drop_task(t);
}

void Membership::on_stop(const std::string& from, const protocol::Stop& s) {
  const int t = c_.beliefs.task_index(s.task);
  if (t < 0) return;
  if (auto* c = c_.commitment(t); c && c->leader == from) {
    negotiator_->drop_task(t);
    c_.beliefs.mark_open(t);
    return;
  }
  const auto& b = c_.beliefs.task(t);
  const int r = c_.beliefs.robot_index(from);
  if (std::find(b.coalition.begin(), b.coalition.end(), r) != b.coalition.end() && !c_.commitment(t))
    c_.beliefs.mark_open(t);
  c_.dirty = true;
}

void Membership::on_failed(const std::string& from, const protocol::Failed& f) {
  if (const int t = c_.beliefs.task_index(f.task); t >= 0) c_.beliefs.forget_saved(t, c_.now);  // not resumed
  on_stop(from, protocol::Stop{f.task, f.members, f.reason});
}

void Membership::on_reqno(const std::string& from, const protocol::ReqnoChange& r, Outbox& out) {
  (void)from;
  const int t = c_.beliefs.task_index(r.task);
  if (t < 0 || r.reqno <= c_.beliefs.task(t).reqno) return;
  c_.beliefs.task(t).reqno = r.reqno;
  c_.dirty = true;
  if (auto* c = c_.commitment(t)) {
    if (c->exec) c->exec->mutable_task().slots = c_.fit.slots(t);
    if (c == &*c_.cur && c->leader == c_.id()) recruit("reqno increased", out);
  }
}

void Membership::on_yield(const std::string& from, const protocol::Yield& y, Outbox& out) {
  const int t = c_.beliefs.task_index(y.task);
  if (t < 0) return;
  if (auto* c = c_.commitment(t); c && contains(c->members, from)) lost_member(from, out);
  c_.dirty = true;
}

void Membership::heard(int r, double at, std::uint64_t cast, bool direct) {
  auto& n = c_.beliefs.news(r);
  const bool news = at > n.last_heard;
  n.last_heard = std::max(n.last_heard, at);
  if (direct) {
    c_.detector.heard(r, cast, n.presumed_failed);
    c_.relayer.heard_directly(r, at);
  }
  // It speaks again (a partition, or a long silence): the presumption was wrong. A relayed
  // message older than what was last heard of it proves nothing new.
  if (n.presumed_failed && (direct || news)) {
    n.presumed_failed = false;
    c_.beliefs.mark_alive(r);
    c_.dirty = true;
    status_due_ = true;  // it missed our news while cut off: tell it where we stand, all of it
    achieved_whole_at_ = -std::numeric_limits<double>::infinity();
  }
}

RobotCommand Membership::execute(const RobotState& state, double dt, Outbox& out) {
  RobotCommand cmd;
  if (c_.cur && c_.cur->exec) {
    auto& c = *c_.cur;
    auto& curcs = c_.beliefs.snapshot().curcs;
    c.exec->set_capacity(curcs);
    if (!c.exec->begun()) c.exec->resume_from(c_.beliefs.saved(c.task));  // docs/allocation.md, Resuming
    const Progress p = c.exec->step(state, dt);
    if (const auto r = c.exec->take_resumed())
      c_.emit({.type = "task_resumed", .task = c_.task(c.task).id, .robots = {c_.id()}, .by = r->robot}, out);
    if (c.exec->capacity() != curcs) curcs = c.exec->capacity(), c_.dirty = true;  // Progress::capacity_delta
    cmd = c.exec->last_command();
    const int reqno = c_.beliefs.task(c.task).reqno;
    if (p.status == Progress::Status::failed) {
      const std::string reason = p.detail.empty() ? "execution failed" : p.detail;
      c_.emit({.type = "task_failed", .task = c_.task(c.task).id, .robots = c.members, .reason = reason}, out);
      c_.send("", protocol::Failed{c_.task(c.task).id, c.members, reason}, out);
      c_.back_off(c.task);
      c_.beliefs.mark_open(c.task);
      c_.beliefs.forget_saved(c.task, c_.now);  // a failed execution is not resumed
      c_.finish_current();
    } else if (p.reqno_needed > reqno) {
      c_.emit({.type = "reqno_changed", .task = c_.task(c.task).id, .robots = {c_.id()}, .reqno = p.reqno_needed,
            .previous = reqno},
           out);
      c_.send("", protocol::ReqnoChange{c_.task(c.task).id, p.reqno_needed, reqno}, out);
      c_.beliefs.task(c.task).reqno = p.reqno_needed;
      c.exec->mutable_task().slots = c_.fit.slots(c.task);
      if (c.leader == c_.id()) recruit("reqno increased", out);
    } else if (p.status == Progress::Status::achieved && c.started) {
      // The leader reports the task achieved once every member said its share is done, so a
      // coalition reports it once, and never credits a member that failed before finishing.
      if (c.leader == c_.id()) {
        c.done.insert(c_.id());
        maybe_achieve(out);
      } else if (!c.done_sent) {
        c_.send(c.leader, protocol::Ready{c_.task(c.task).id, c.leader, true}, out);
        c.done_sent = true;
      }
    } else if (p.in_place && !c.in_place) {
      c.in_place = true;
      if (c.leader == c_.id()) {
        c.ready.insert(c_.id());
        maybe_start(out);
      } else {
        c_.send(c.leader, protocol::Ready{c_.task(c.task).id, c.leader}, out);
        c.ready_sent = true;
      }
    }
  }

  return cmd;
}

}  // namespace demir::agent
