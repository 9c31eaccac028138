// The agent's tick, message dispatch and cost helpers. Negotiation is in negotiator.cpp, the
// precaution routines in precaution.cpp; docs/allocation.md explains the rules.
#include <demir/agent/agent.hpp>
#include <demir/protocol/codec.hpp>
#include <demir/protocol/timing.hpp>
#include <demir/staffing/reqno_rule.hpp>
#include <demir/staffing/staffing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace demir::agent {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A task whose reqcs exceeds the consumable capacity left is out of reach: its cost is
// infinite, so the robot neither selects nor bids for it (docs/dptss.md, capacity).
bool affordable(const Task& t, double curcs) { return t.reqcs <= curcs; }
// FNV-1a: the same seed on every platform, unlike std::hash.
std::uint64_t seed_of(std::uint64_t seed, const std::string& id) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (const unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  return h;
}
}

class Agent::Costs final : public selection::CostOracle {
 public:
  explicit Costs(const Agent& a) : a_(a) {}
  [[nodiscard]] double cost(int task) const override {
    if (a_.cur_ && a_.cur_->task == task) return a_.remaining(*a_.cur_);
    if (!affordable(a_.task(task), a_.beliefs_.snapshot().curcs)) return kInf;
    // Weighing a switch: the alternative is to drop the current task and go from here.
    if (switching) return a_.barred_now(task) ? kInf : a_.cost_from(task, a_.state_.pose);
    return a_.my_cost(task);
  }
  bool switching{false};
  [[nodiscard]] double join_cost(int task) const override {
    return a_.barred_now(task) ? kInf : a_.cost_from(task, a_.state_.pose);
  }

 private:
  const Agent& a_;
};

Agent::Agent(AgentSetup setup)
    : setup_(std::move(setup)),
      costs_(std::make_unique<Costs>(*this)),
      view_(setup_.mission->scenario, setup_.spatial),
      beliefs_(*setup_.mission, *setup_.team, setup_.spec.id, *costs_, setup_.team_index),
      relayer_(beliefs_.robot_count(),
               relay_hops(setup_.config.relay_hops, setup_.team->robots.size(), setup_.radio_range,
                          setup_.mission->scenario.arena.norm()),
               2.0 * keepalive_period() + setup_.delivery_delay, setup_.config.failure_timeout),
      detector_(beliefs_.robot_count(), setup_.config.failure_timeout, keepalive_period(), path_delay()),
      rng_(seed_of(setup_.seed, setup_.spec.id)) {
  if (setup_.spec.start) state_.pose = *setup_.spec.start;
  // A radio that does not reach across the arena: silence mostly means out of range, relayed or
  // not (two robots have nobody to relay through, and must still meet at their task: campaign
  // seed 1, run6169).
  beliefs_.snapshot().unheard_count = setup_.radio_range < setup_.mission->scenario.arena.norm();
  // Traffic rules (docs/allocation.md): delta statuses by default (periodic ones stay available
  // for comparison); deferred announces on request (they change who auctions on cost ties).
  periodic_status_ = setup_.config.periodic_statuses;
  defer_announce_ = setup_.config.defer_announce;
  for (const auto& t : setup_.mission->tasks()) {
    const auto ct = setup_.cost_functions.find(t.type);
    cost_function_of_.push_back(ct == setup_.cost_functions.end() ? nullptr : ct->second.get());
    const auto tt = setup_.task_types.find(t.type);
    type_of_.push_back(tt == setup_.task_types.end() ? nullptr : tt->second.get());
    if (!type_of_.back()) {
      required_.emplace_back();
      continue;
    }
    auto req = type_of_.back()->required_capabilities();
    std::sort(req.begin(), req.end());
    required_.emplace_back(std::move(req));
  }
  cost_memo_.resize(type_of_.size());
  // Capability masks, when the mission names at most 64 capabilities (slots and task types).
  auto name = [&](const std::string& c) {
    if (caps_.bit.size() < 64) caps_.bit.try_emplace(c, static_cast<int>(caps_.bit.size()));
    else if (!caps_.bit.count(c)) caps_.masks = false;
  };
  for (const auto& t : setup_.mission->tasks())
    for (const auto& s : t.slots)
      for (const auto& c : s.capabilities) name(c);
  for (const auto& req : required_)
    if (req)
      for (const auto& c : *req) name(c);
  for (const auto& r : beliefs_.snapshot().robots) caps_.robot.push_back(mask_of(r.capabilities));
  for (const auto& req : required_) caps_.required.push_back(req ? mask_of(*req) : 0);
  for (const auto& t : setup_.mission->tasks()) {
    auto& masks = caps_.slots.emplace_back();
    for (const auto& s : t.slots) masks.push_back(mask_of(s.capabilities));
  }
}

Agent::~Agent() = default;

double Agent::retry_delay() {
  // Spread over more than an auction's window: over a radio that delays, robots that each need
  // the other retried within one window of each other forever, each bound to its own auction
  // (campaign seed 1, run753). With instant delivery the window is 0: a heartbeat, as before.
  const double slot = setup_.config.heartbeat_period + auction_window();
  return slot * (0.5 + std::uniform_real_distribution<double>(0.0, 1.0)(rng_));
}

std::string Agent::current_task() const { return cur_ ? task(cur_->task).id : std::string(); }

void Agent::send(const std::string& to, protocol::Body body, Outbox& out) {
  protocol::Message m;
  m.sender = id();
  m.seq = ++seq_;
  m.time = now_;
  m.body = std::move(body);
  if (const int r = to.empty() || !relayer_.on() ? -1 : beliefs_.robot_index(to); r >= 0 && !relayer_.neighbour(r, now_)) {
    // Not heard directly of late: out of range, maybe; every robot passes it on, addressed.
    send("", protocol::Relay{protocol::encode(m), to, 1}, out);
    return;
  }
  if (to.empty()) {
    m.cast = ++cast_;
    last_broadcast_ = now_;
  }
  out.messages.push_back({to, std::move(m)});
}

void Agent::emit(Event e, Outbox& out) {
  e.t = now_;
  out.events.push_back(std::move(e));
}

RobotCommand Agent::step(double now, double dt, const RobotState& state, Outbox& out) {
  now_ = now;
  dt_ = dt;
  state_ = state;
  view_.set_now(now);
  view_.perceive(state);
  auto& me = beliefs_.news(beliefs_.snapshot().self);
  me.position = state.pose.position, me.known_position = true;
  me.last_heard = now;
  beliefs_.snapshot().now = now;

  check_timeouts(out);
  if (now >= next_heartbeat_) heartbeat(out);
  if (now >= backoff_wake_) {
    // A back-off ended: the task may be selected again.
    dirty_ = true;
    backoff_wake_ = std::numeric_limits<double>::infinity();
    for (const auto& [t, b] : backoff_)
      if (b.until > now) backoff_wake_ = std::min(backoff_wake_, b.until);
  }
  // A deferred announce whose quiet round never came (a driver without quiet rounds): decide
  // again, this time announcing.
  if (deferred_ >= 0 && deferred_at_ < now) dirty_ = true;

  RobotCommand cmd;
  if (cur_ && cur_->exec) {
    auto& c = *cur_;
    auto& curcs = beliefs_.snapshot().curcs;
    c.exec->set_capacity(curcs);
    if (!c.exec->begun()) c.exec->resume_from(beliefs_.saved(c.task));  // docs/allocation.md, Resuming
    const Progress p = c.exec->step(state, dt);
    if (const auto r = c.exec->take_resumed())
      emit({.type = "task_resumed", .task = task(c.task).id, .robots = {id()}, .by = r->robot}, out);
    if (c.exec->capacity() != curcs) curcs = c.exec->capacity(), dirty_ = true;  // Progress::capacity_delta
    cmd = c.exec->last_command();
    const int reqno = beliefs_.task(c.task).reqno;
    if (p.status == Progress::Status::failed) {
      const std::string reason = p.detail.empty() ? "execution failed" : p.detail;
      emit({.type = "task_failed", .task = task(c.task).id, .robots = c.members, .reason = reason}, out);
      send("", protocol::Failed{task(c.task).id, c.members, reason}, out);
      back_off(c.task);
      beliefs_.mark_open(c.task);
      beliefs_.forget_saved(c.task, now);  // a failed execution is not resumed
      finish_current(out);
    } else if (p.reqno_needed > reqno) {
      emit({.type = "reqno_changed", .task = task(c.task).id, .robots = {id()}, .reqno = p.reqno_needed,
            .previous = reqno},
           out);
      send("", protocol::ReqnoChange{task(c.task).id, p.reqno_needed, reqno}, out);
      beliefs_.task(c.task).reqno = p.reqno_needed;
      c.exec->mutable_task().slots = slots(c.task);
      if (c.leader == id()) recruit("reqno increased", out);
    } else if (p.status == Progress::Status::achieved && c.started) {
      // The leader reports the task achieved once every member said its share is done, so a
      // coalition reports it once, and never credits a member that failed before finishing.
      if (c.leader == id()) {
        c.done.insert(id());
        maybe_achieve(out);
      } else if (!c.done_sent) {
        send(c.leader, protocol::Ready{task(c.task).id, c.leader, true}, out);
        c.done_sent = true;
      }
    } else if (p.in_place && !c.in_place) {
      c.in_place = true;
      if (c.leader == id()) {
        c.ready.insert(id());
        maybe_start(out);
      } else {
        send(c.leader, protocol::Ready{task(c.task).id, c.leader}, out);
        c.ready_sent = true;
      }
    }
  }

  for (auto it = auctions_.begin(); it != auctions_.end();) {
    const auto id = it++->first;
    const auto& a = auctions_.at(id);
    if (!a.awarding && a.deadline > 0 && now >= a.deadline) close_auction(id, out);
  }
  decide(out);
  return cmd;
}

void Agent::receive(double now, const std::vector<protocol::Message>& inbox, Outbox& out) {
  Inbox shared;
  shared.reserve(inbox.size());
  for (const auto& m : inbox) shared.push_back({&m});
  receive(now, shared, out);
}

void Agent::receive(double now, const Inbox& inbox, Outbox& out) {
  now_ = now;
  beliefs_.snapshot().now = now;  // what the messages set is dated (Beliefs::coalition_time)
  view_.set_now(now);
  rank_announces(inbox);
  for (const auto& d : inbox) {
    const auto& m = *d.message;
    const MessageIds* ids = d.ids;
    if (!ids || !ids->of(beliefs_.robot_ids(), beliefs_.mission())) {
      resolve(m, beliefs_.robot_ids(), beliefs_.mission(), own_ids_);
      ids = &own_ids_;
    }
    const int r = ids->sender;
    if (r == beliefs_.snapshot().self) continue;
    if (r < 0 || !beliefs_.first_time(r, m.seq)) continue;  // not of this team, or a duplicate
    heard(r, now, m.cast, true);
    if (const auto* relay = std::get_if<protocol::Relay>(&m.body)) {
      unwrap(*relay, r, out);
      continue;
    }
    if (m.cast && relayer_.on() && relay_helps(r, -1))
      if (auto relay = relayer_.pass_on(m, protocol::encode(m), "", 0, id(), now_)) send("", std::move(*relay), out);
    handle(m, *ids, out);
  }
  resolve_awards(out);
  note_commitment();
}

void Agent::heard(int r, double at, std::uint64_t cast, bool direct) {
  auto& n = beliefs_.news(r);
  const bool news = at > n.last_heard;
  n.last_heard = std::max(n.last_heard, at);
  if (direct) {
    detector_.heard(r, cast, n.presumed_failed);
    relayer_.heard_directly(r, at);
  }
  // It speaks again (a partition, or a long silence): the presumption was wrong. A relayed
  // message older than what was last heard of it proves nothing new.
  if (n.presumed_failed && (direct || news)) {
    n.presumed_failed = false;
    beliefs_.mark_alive(r);
    dirty_ = true;
    status_due_ = true;  // it missed our news while cut off: tell it where we stand, all of it
    achieved_whole_at_ = -std::numeric_limits<double>::infinity();
  }
}

void Agent::unwrap(const protocol::Relay& relay, int last_hop, Outbox& out) {
  auto d = protocol::decode(relay.message);
  if (!d.message || std::holds_alternative<protocol::Relay>(d.message->body)) return;  // relays never nest
  const auto& m = *d.message;
  resolve(m, beliefs_.robot_ids(), beliefs_.mission(), relay_ids_);
  const int r = relay_ids_.sender;
  if (r < 0 || r == beliefs_.snapshot().self || m.time > now_ || !beliefs_.first_time(r, m.seq)) return;
  heard(r, m.time, 0, false);
  if (relay_helps(last_hop, relay.to.empty() ? -1 : beliefs_.robot_index(relay.to)))
    if (auto next = relayer_.pass_on(m, relay.message, relay.to, relay.hops, id(), now_)) send("", std::move(*next), out);
  if (relay.to.empty() || relay.to == id()) handle(m, relay_ids_, out);
}

void Agent::quiet(double now, Outbox& out) {
  now_ = now;
  beliefs_.snapshot().now = now;
  std::vector<std::uint64_t> due;
  for (const auto& [id, a] : auctions_)
    if (!a.awarding && a.deadline <= 0) due.push_back(id);
  for (auto id : due) close_auction(id, out);
  announce_deferred(out);  // after closing: its own new auction waits for its bids
  // News of this instant (a task achieved, a robot freed) is acted on in this instant, not at
  // the next tick: with zero latency a schedule's makespan then measures the decisions alone.
  decide(out);
}

void Agent::handle(const protocol::Message& m, const MessageIds& ids, Outbox& out) {
  using namespace protocol;
  const auto& from = m.sender;
  std::visit(
      [&](const auto& b) {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, Announce>) on_announce(from, m.time, b, ids, out);
        else if constexpr (std::is_same_v<T, Bid>) b.auction == 0 ? on_join_request(from, b, out) : on_bid(from, b, out);
        else if constexpr (std::is_same_v<T, Award>) on_award(from, b, ids, out);
        else if constexpr (std::is_same_v<T, Reply>) on_reply(from, b, out);
        else if constexpr (std::is_same_v<T, Cancel>) on_cancel(from, b, out);
        else if constexpr (std::is_same_v<T, Ready>) on_ready(from, b, out);
        else if constexpr (std::is_same_v<T, Start>) on_start(from, b, ids);
        else if constexpr (std::is_same_v<T, Stop>) on_stop(from, b);
        else if constexpr (std::is_same_v<T, Achieved>) on_achieved(ids.task);
        else if constexpr (std::is_same_v<T, Failed>) on_failed(from, b);
        else if constexpr (std::is_same_v<T, ReqnoChange>) on_reqno(from, b, out);
        else if constexpr (std::is_same_v<T, Yield>) on_yield(from, b, out);
        else if constexpr (std::is_same_v<T, Status>) on_status(from, m.time, b, ids, out);
      },
      m.body);
}

// ---- timing -----------------------------------------------------------------------------

// Flooding costs a copy per robot per message: on a 41-robot team over a 3.5 m radio (half a
// 5 m arena's diagonal) every robot heard most others directly, and plain flooding sent 18
// times the messages of this rule (docs/allocation.md, Partial connectivity). A robot passes a message on only when some robot (the addressee, if named) is
// believed beyond 80 % of the range from the copy's sender and nearer to this one, or its
// position is unknown; the margin covers robots that moved since their last status.
bool Agent::relay_helps(int last_hop, int to) const {
  const auto& from = beliefs_.news(last_hop);
  if (!from.known_position || !std::isfinite(setup_.radio_range)) return true;
  const double covered = 0.8 * setup_.radio_range;
  const Vec2 here = state_.pose.position;
  const auto misses = [&](int r) {
    const auto& n = beliefs_.news(r);
    if (!n.known_position) return true;
    const double d = (n.position - from.position).norm();
    return d > covered && (n.position - here).norm() < d;
  };
  if (to >= 0) return misses(to);
  const int self = beliefs_.snapshot().self;
  for (int r = 0; r < static_cast<int>(beliefs_.robot_count()); ++r)
    if (r != self && r != last_hop && misses(r)) return true;
  return false;
}

double Agent::round_trip() const { return protocol::round_trip(path_delay(), dt_); }

double Agent::path_delay() const {
  return setup_.delivery_delay * (relayer_.on() ? static_cast<double>(relayer_.max_hops()) : 1.0);
}

// agent.auction_deadline when set; else, over a radio that delays, long enough for the announce
// to reach every bidder and its bid to come back; else 0 (the quiet round closes it: with
// instant delivery every bid is in by then). Over a radio that also loses, an announce and its
// bid both arrive with (1 - loss)^2; the announce is repeated every heartbeat (repeat_announces),
// and the window leaves room for as many repeats as bring 99 % of the bids in.
double Agent::auction_window() const {
  if (setup_.config.auction_deadline > 0) return setup_.config.auction_deadline;
  const double rt = round_trip();
  if (rt <= 0) return 0.0;
  const double miss = 1.0 - std::pow(1.0 - detector_.team_loss(), 2.0);
  if (miss <= 0) return rt;
  const double repeats = std::ceil(std::log(0.01) / std::log(std::min(miss, 0.99))) - 1.0;
  return rt + setup_.config.heartbeat_period * std::clamp(repeats, 0.0, 10.0);
}

// ---- costs and slots -------------------------------------------------------------------

double Agent::cost_from(int t, const Pose2& from) const {
  const auto i = static_cast<std::size_t>(t);
  const CostFunction* f = cost_function_of_[i];
  if (!f) return kInf;
  auto& m = cost_memo_[i];
  if (m.valid && m.view == view_.version() && m.from.position == from.position && m.from.heading == from.heading)
    return m.cost;
  const double c = f->cost(CostQuery{task(t), setup_.spec, from, view_, type_of_[i]});
  m = {from, view_.version(), std::isnan(c) ? kInf : c, true};
  return m.cost;
}

Pose2 Agent::final_pose(const Commitment& c) const {
  const auto& tk = task(c.task);
  if (const TaskType* type = type_of_[static_cast<std::size_t>(c.task)]) {
    if (const auto at = type->final_location(tk, view_)) return Pose2{*at, state_.pose.heading};
    if (const auto at = type->start_location(tk, view_)) return Pose2{*at, state_.pose.heading};
  }
  return state_.pose;
}

double Agent::remaining(const Commitment& c) const {
  const TaskType* type = type_of_[static_cast<std::size_t>(c.task)];
  const double duration = type ? type->estimated_duration(task(c.task), view_) : 0;
  if (c.started) return std::max(0.0, c.started_at + duration - now_);
  return cost_from(c.task, state_.pose);
}

// Growing delay: heartbeat_period after the first failure, doubling with each one, at most 32
// periods, so a task that fails for this robot every time costs the team ever less of its time,
// while a transient failure (knocked off course, a robot in the way) is retried soon.
void Agent::back_off(int t) {
  auto& b = backoff_[t];
  ++b.failures;
  b.until = now_ + setup_.config.heartbeat_period * std::ldexp(1.0, std::min(b.failures - 1, 5));
  retry_after_[t] = std::max(retry_after_[t], b.until);
  backoff_wake_ = std::min(backoff_wake_, b.until);
}

bool Agent::backing_off(int t) const {
  const auto it = backoff_.find(t);
  return it != backoff_.end() && now_ < it->second.until;
}

bool Agent::barred_now(int t) const {
  if (backing_off(t)) return true;
  const TaskType* type = type_of_[static_cast<std::size_t>(t)];
  return type && !type->can_begin(task(t), state_);
}

double Agent::my_cost(int t) const {
  if (!affordable(task(t), beliefs_.snapshot().curcs) || backing_off(t)) return kInf;
  // A busy robot would begin after its current task, in a state not known yet (what it holds
  // then): only its back-off counts.
  if (!cur_) return barred_now(t) ? kInf : cost_from(t, state_.pose);
  return remaining(*cur_) + cost_from(t, final_pose(*cur_));
}

std::vector<Slot> Agent::slots(int t) const {
  return staffing::slots_for_reqno(task(t).slots, beliefs_.task(t).reqno);
}

bool Agent::fits(const std::vector<std::string>& caps, const std::vector<std::string>& slot_caps, int t) const {
  auto has = [&](const std::vector<std::string>& need) {
    return std::includes(caps.begin(), caps.end(), need.begin(), need.end());
  };
  const auto& req = required_[static_cast<std::size_t>(t)];
  return req && has(slot_caps) && has(*req);
}

bool Agent::fits(int r, const std::vector<std::string>& slot_caps, std::uint64_t slot_mask, int t) const {
  if (!caps_.masks) return fits(beliefs_.snapshot().robots[static_cast<std::size_t>(r)].capabilities, slot_caps, t);
  const std::uint64_t have = caps_.robot[static_cast<std::size_t>(r)], need = slot_mask | caps_.required[static_cast<std::size_t>(t)];
  return required_[static_cast<std::size_t>(t)] && (have & need) == need;
}

std::uint64_t Agent::mask_of(const std::vector<std::string>& caps) const {
  std::uint64_t m = 0;
  for (const auto& c : caps)
    if (const auto it = caps_.bit.find(c); it != caps_.bit.end()) m |= std::uint64_t{1} << it->second;
  return m;
}

bool Agent::suitable(int r, int t) const {
  const auto& slots = task(t).slots;
  const auto& masks = caps_.slots[static_cast<std::size_t>(t)];
  for (std::size_t k = 0; k < slots.size(); ++k)
    if (fits(r, slots[k].capabilities, masks[k], t)) return true;
  return false;
}

std::optional<std::vector<int>> Agent::fill(int t, const std::vector<int>& keep, const std::vector<int>& ranked) const {
  // The slots with the run-time reqno (slots(), in the mission's order, so each has its mask in
  // caps_.slots); the staffing module matches robots to them.
  const auto slots = this->slots(t);
  const auto& masks = caps_.slots[static_cast<std::size_t>(t)];
  std::vector<int> counts;
  for (const auto& s : slots) counts.push_back(s.count);
  auto rows = [&](const std::vector<int>& robots) {
    std::vector<staffing::SlotRow> out;
    out.reserve(robots.size());
    for (const int r : robots) {
      staffing::SlotRow row = 0;
      for (std::size_t k = 0; r >= 0 && k < slots.size(); ++k)
        if (fits(r, slots[k].capabilities, masks[k], t)) row |= staffing::slot_bit(k);
      out.push_back(row);
    }
    return out;
  };
  const auto taken = staffing::choose(counts, rows(keep), rows(ranked));
  if (!taken) return std::nullopt;
  std::vector<int> chosen;
  chosen.reserve(taken->size());
  for (const std::size_t i : *taken) chosen.push_back(ranked[i]);
  return chosen;
}

std::optional<std::vector<std::string>> Agent::fill(int t, const std::vector<std::string>& keep,
                                                    const std::vector<std::string>& ranked) const {
  auto indices = [&](const std::vector<std::string>& ids) {
    std::vector<int> out;
    out.reserve(ids.size());
    for (const auto& id : ids) out.push_back(beliefs_.robot_index(id));
    return out;
  };
  const auto chosen = fill(t, indices(keep), indices(ranked));
  if (!chosen) return std::nullopt;
  std::vector<std::string> out;
  out.reserve(chosen->size());
  for (const int r : *chosen) out.push_back(beliefs_.robot_id(r));
  return out;
}

std::string Agent::leader_of(const std::string& auctioneer, const std::vector<std::string>& members) {
  if (std::find(members.begin(), members.end(), auctioneer) != members.end()) return auctioneer;
  return members.empty() ? std::string() : *std::min_element(members.begin(), members.end());
}

Agent::Commitment* Agent::commitment(int t) {
  if (cur_ && cur_->task == t) return &*cur_;
  if (next_ && next_->task == t) return &*next_;
  return nullptr;
}

// Whether the robots believed alive and free to join (uncommitted, or on a solo task they
// would bid from) can fill the task's slots now. An auction that cannot fill them only costs
// every robot a round of messages, and on big teams these futile rounds dominate.
//
// Over a radio that does not reach across the arena, robots presumed failed count as free:
// silence mostly means out of range, and the task is staged for them (needs_unheard).
bool Agent::staffable_now(int t) const {
  const auto& robots = beliefs_.snapshot().robots;
  std::vector<int> free;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (!robots[r].alive) {
      if (beliefs_.snapshot().unheard_count) free.push_back(static_cast<int>(r));
      continue;
    }
    const int c = robots[r].task;
    const bool solo = c >= 0 && beliefs_.task(c).coalition.size() <= 1;
    if (c < 0 || solo || static_cast<int>(r) == beliefs_.snapshot().self) free.push_back(static_cast<int>(r));
  }
  return fill(t, {}, free).has_value();
}

bool Agent::needs_unheard(int t) const {
  if (!beliefs_.snapshot().unheard_count) return false;
  const auto& robots = beliefs_.snapshot().robots;
  std::vector<int> heard;
  for (std::size_t r = 0; r < robots.size(); ++r)
    if (robots[r].alive) heard.push_back(static_cast<int>(r));
  return !fill(t, {}, heard) && staffable_now(t);
}

// ---- selection --------------------------------------------------------------------------

// Announcement storms: when a task becomes eligible, every idle suitable robot's policy tends
// to pick it in the same tick, and each announce, conflict cancel and re-bid reached the whole
// team (O(n^2) per task). An idle robot therefore leaves a fresh announce to the lowest-id
// robot it believes alive, idle and suitable for the task; it bids in that auction when the
// announce arrives, and announces itself in the quiet round (or its next tick) only if nobody
// announced the task by then. Who announces does not choose the coalition (the bids do), and
// the same-task conflict rule still settles the auctions that do start together. Off unless
// `agent.defer_announce: true` (PSPLIB's lean traffic turns it on; all 480 j30 instances are
// achieved with it), because on cost ties it changes which robot auctions.
bool Agent::defers_announce(int t) const {
  if (!defer_announce_) return false;
  const auto& robots = beliefs_.snapshot().robots;
  const int self = beliefs_.snapshot().self;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (static_cast<int>(r) == self || !robots[r].alive || robots[r].task >= 0) continue;
    if (!(robots[r].id < id()) || !suitable(static_cast<int>(r), t)) continue;
    // Only to a robot whose cost, from where we believe it is, equals ours: the same-task
    // conflict rule would let the lower id win anyway, so no auction is lost by deferring.
    const auto& spec = setup_.team->robots[r];  // beliefs hold the team in its order
    const auto& n = beliefs_.news(static_cast<int>(r));
    if (!n.known_position) continue;
    const CostFunction* f = cost_function_of_[static_cast<std::size_t>(t)];
    if (!f) continue;
    const CostQuery q{task(t), spec, Pose2{n.position, 0.0}, view_, type_of_[static_cast<std::size_t>(t)]};
    if (f->cost(q) == cost_from(t, state_.pose)) return true;
  }
  return false;
}

void Agent::announce_deferred(Outbox& out) {
  if (deferred_ < 0) return;
  const int t = deferred_;
  deferred_ = -1;
  dirty_ = true;  // whatever happens now, look again next tick (a back-off may block it here)
  if (cur_ || next_ || !auctions_.empty() || beliefs_.task(t).state() != TaskState::open) return;
  if (const auto it = retry_after_.find(t); it != retry_after_.end() && now_ < it->second) return;
  for (const auto& [key, h] : heard_)
    if (h.task == t) return;  // announced by someone else: our bid is in
  if (!staffable_now(t)) return;
  open_auction(t, {}, out);
}

void Agent::decide(Outbox& out) {
  if (!setup_.policy || !dirty_) return;
  if (!auctions_.empty() || next_) return;                            // busy negotiating
  if (cur_ && (cur_->members.size() > 1 || cur_->leader != id())) return;  // coalitions never switch
  dirty_ = false;
  const auto t0 = std::chrono::steady_clock::now();
  // A solo robot that has not begun its task yet may still switch (see docs/allocation.md).
  costs_->switching = cur_ && !cur_->started;
  const auto d = setup_.policy->decide(beliefs_.snapshot());
  costs_->switching = false;
  out.decision_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  using K = selection::DecisionKind;
  if (d.kind == K::join && d.task >= 0) return join(d.task, out);
  if (d.task < 0 || (d.kind != K::auction && d.kind != K::begin_directly)) return;
  if (beliefs_.task(d.task).state() != TaskState::open) return;
  if (const auto it = retry_after_.find(d.task); it != retry_after_.end() && now_ < it->second) {
    dirty_ = true;  // look again once the back-off has passed
    return;
  }
  // Someone's auction for it is open: bid there (already done on its announce) rather than
  // start a competing one.
  for (const auto& [key, h] : heard_)
    if (h.task == d.task) return;
  if (!staffable_now(d.task)) return;  // re-decided when beliefs change (a robot frees up)
  // Our bid is out in another's auction that has not ended yet: an auction of our own would
  // bind us, and we would decline the Award our bid asked for (campaign seed 1, run753: two
  // robots that each needed the other, over a 1 s latency, never formed either coalition).
  if (!cur_)
    for (const auto& [key, h] : heard_)
      if (h.bid && h.announce.deadline > 0 && now_ <= h.announce.deadline + path_delay() + dt_) {
        dirty_ = true;
        return;
      }
  if (!cur_ && !(deferred_ == d.task && deferred_at_ < now_) && defers_announce(d.task)) {
    deferred_ = d.task, deferred_at_ = now_;
    return;
  }
  deferred_ = -1;
  if (cur_) {
    // Task switching: a solo robot yields its task when the new one is cheaper by the margin.
    const double keep = remaining(*cur_), other = cost_from(d.task, state_.pose);
    if (!(other < (1.0 - setup_.config.switch_margin) * keep)) return;
    const auto& old = task(cur_->task).id;
    emit({.type = "yielded", .task = old, .robots = {id()}, .for_task = task(d.task).id}, out);
    if (cur_->started) emit({.type = "task_stopped", .task = old, .robots = {id()}, .reason = "yielded"}, out);
    send("", protocol::Yield{old, task(d.task).id}, out);
    send("", protocol::Stop{old, {id()}, "yielded"}, out);
    beliefs_.mark_open(cur_->task);
    cur_.reset();
    beliefs_.set_commitment(beliefs_.snapshot().self, -1);
  }
  open_auction(d.task, {}, out);
}

}  // namespace demir::agent
