// The thin agent: the tick, the message routing and relaying. Negotiation is the Negotiator's
// (negotiator.cpp), liveness and the coalition the Membership's (membership.cpp), what they share
// the Context's (context.cpp); docs/allocation.md explains the rules.
#include <demir/agent/agent.hpp>

#include "context.hpp"
#include "idle_motion.hpp"
#include "membership.hpp"
#include "negotiator.hpp"

#include <demir/protocol/codec.hpp>

#include <chrono>
#include <cmath>

namespace demir::agent {

Agent::Agent(AgentSetup setup)
    : c_(std::make_unique<Context>(std::move(setup))),
      negotiator_(std::make_unique<Negotiator>(*c_)),
      membership_(std::make_unique<Membership>(*c_)),
      idle_(std::make_unique<IdleMotion>(*c_)) {
  negotiator_->set_membership(*membership_);
  membership_->set_negotiator(*negotiator_);
}

Agent::~Agent() = default;

const std::string& Agent::id() const { return c_->id(); }
bool Agent::busy() const { return c_->cur.has_value(); }
bool Agent::wants_step() const { return c_->cur && c_->cur->exec && !c_->cur->exec->begun(); }
std::string Agent::current_task() const { return c_->cur ? c_->task(c_->cur->task).id : std::string(); }
bool Agent::executing() const { return c_->cur && c_->cur->started; }
const Beliefs& Agent::beliefs() const { return c_->beliefs; }
std::size_t Agent::open_auctions() const { return negotiator_->open_auctions(); }

RobotCommand Agent::step(double now, double dt, const RobotState& state, Outbox& out) {
  auto& c = *c_;
  c.now = now;
  c.dt = dt;
  c.state = state;
  c.view.set_now(now);
  c.view.perceive(state);
  auto& me = c.beliefs.news(c.beliefs.snapshot().self);
  me.position = state.pose.position, me.known_position = true;
  me.last_heard = now;
  c.beliefs.snapshot().now = now;

  membership_->check_timeouts(out);
  membership_->heartbeat_if_due(out);
  c.wake_from_backoff();
  // A deferred announce whose quiet round never came (a driver without quiet rounds): decide
  // again, this time announcing.
  if (negotiator_->deferred_overdue()) c.dirty = true;
  RobotCommand cmd = membership_->execute(state, dt, out);
  negotiator_->close_due(out);
  decide(out);
  // Idle and waiting on news from out of range: go and look; else out of the way of the robots
  // coming to their task (idle_motion.cpp).
  if (!c.cur) cmd = idle_->command(negotiator_->bound());
  else idle_->committed();
  return cmd;
}

void Agent::receive(double now, const std::vector<protocol::Message>& inbox, Outbox& out) {
  Inbox shared;
  shared.reserve(inbox.size());
  for (const auto& m : inbox) shared.push_back({&m});
  receive(now, shared, out);
}

void Agent::receive(double now, const Inbox& inbox, Outbox& out) {
  auto& c = *c_;
  c.now = now;
  c.beliefs.snapshot().now = now;  // what the messages set is dated (Beliefs::coalition_time)
  c.view.set_now(now);
  negotiator_->rank_announces(inbox);
  for (const auto& d : inbox) {
    const auto& m = *d.message;
    const MessageIds* ids = d.ids;
    if (!ids || !ids->of(c.beliefs.robot_ids(), c.beliefs.mission())) {
      resolve(m, c.beliefs.robot_ids(), c.beliefs.mission(), own_ids_);
      ids = &own_ids_;
    }
    const int r = ids->sender;
    if (r == c.beliefs.snapshot().self) continue;
    if (r < 0 || !c.beliefs.first_time(r, m.seq)) continue;  // not of this team, or a duplicate
    membership_->heard(r, now, m.cast, true);
    if (const auto* relay = std::get_if<protocol::Relay>(&m.body)) {
      unwrap(*relay, r, out);
      continue;
    }
    if (m.cast && c.relayer.on() && relay_helps(r, -1))
      if (auto relay = c.relayer.pass_on(m, protocol::encode(m), "", 0, id(), now)) c.send("", std::move(*relay), out);
    handle(m, *ids, out);
  }
  negotiator_->resolve_awards(out);
  membership_->note_commitment();
}

void Agent::unwrap(const protocol::Relay& relay, int last_hop, Outbox& out) {
  auto& c = *c_;
  auto d = protocol::decode(relay.message);
  if (!d.message || std::holds_alternative<protocol::Relay>(d.message->body)) return;  // relays never nest
  const auto& m = *d.message;
  resolve(m, c.beliefs.robot_ids(), c.beliefs.mission(), relay_ids_);
  const int r = relay_ids_.sender;
  if (r < 0 || r == c.beliefs.snapshot().self || m.time > c.now || !c.beliefs.first_time(r, m.seq)) return;
  membership_->heard(r, m.time, 0, false);
  if (relay_helps(last_hop, relay.to.empty() ? -1 : c.beliefs.robot_index(relay.to)))
    if (auto next = c.relayer.pass_on(m, relay.message, relay.to, relay.hops, id(), c.now)) c.send("", std::move(*next), out);
  if (relay.to.empty() || relay.to == id()) handle(m, relay_ids_, out);
}

void Agent::quiet(double now, Outbox& out) {
  c_->now = now;
  c_->beliefs.snapshot().now = now;
  negotiator_->close_quiet(out);
  // News of this instant (a task achieved, a robot freed) is acted on in this instant, not at
  // the next tick: with zero latency a schedule's makespan then measures the decisions alone.
  decide(out);
}

void Agent::handle(const protocol::Message& m, const MessageIds& ids, Outbox& out) {
  using namespace protocol;
  const auto& from = m.sender;
  auto& n = *negotiator_;
  auto& mb = *membership_;
  std::visit(
      [&](const auto& b) {
        using T = std::decay_t<decltype(b)>;
        if constexpr (std::is_same_v<T, Announce>) n.on_announce(from, m.time, b, ids, out);
        else if constexpr (std::is_same_v<T, Bid>) b.auction == 0 ? n.on_join_request(from, b, out) : n.on_bid(from, b, out);
        else if constexpr (std::is_same_v<T, Award>) n.on_award(from, b, ids, out);
        else if constexpr (std::is_same_v<T, Reply>) n.on_reply(from, b, out);
        else if constexpr (std::is_same_v<T, Cancel>) n.on_cancel(from, b, out);
        else if constexpr (std::is_same_v<T, Ready>) mb.on_ready(from, b, out);
        else if constexpr (std::is_same_v<T, Start>) mb.on_start(from, b, ids);
        else if constexpr (std::is_same_v<T, Stop>) mb.on_stop(from, b);
        else if constexpr (std::is_same_v<T, Achieved>) mb.on_achieved(ids.task);
        else if constexpr (std::is_same_v<T, Failed>) mb.on_failed(from, b);
        else if constexpr (std::is_same_v<T, ReqnoChange>) mb.on_reqno(from, b, out);
        else if constexpr (std::is_same_v<T, Yield>) mb.on_yield(from, b, out);
        else if constexpr (std::is_same_v<T, Status>) mb.on_status(from, m.time, b, ids, out);
      },
      m.body);
}

// Flooding costs a copy per robot per message: on a 41-robot team over a 3.5 m radio (half a
// 5 m arena's diagonal) every robot heard most others directly, and plain flooding sent 18
// times the messages of this rule (docs/allocation.md, Partial connectivity). A robot passes a message on only when some robot (the addressee, if named) is
// believed beyond 80 % of the range from the copy's sender and nearer to this one, or its
// position is unknown; the margin covers robots that moved since their last status.
bool Agent::relay_helps(int last_hop, int to) const {
  const auto& from = c_->beliefs.news(last_hop);
  if (!from.known_position || !std::isfinite(c_->setup.radio_range)) return true;
  const double covered = 0.8 * c_->setup.radio_range;
  const Vec2 here = c_->state.pose.position;
  const auto misses = [&](int r) {
    const auto& n = c_->beliefs.news(r);
    if (!n.known_position) return true;
    const double d = (n.position - from.position).norm();
    return d > covered && (n.position - here).norm() < d;
  };
  if (to >= 0) return misses(to);
  const int self = c_->beliefs.snapshot().self;
  for (int r = 0; r < static_cast<int>(c_->beliefs.robot_count()); ++r)
    if (r != self && r != last_hop && misses(r)) return true;
  return false;
}

void Agent::decide(Outbox& out) {
  auto& c = *c_;
  if (!c.setup.policy || !c.dirty) return;
  if (negotiator_->bound() || c.next) return;                        // busy negotiating
  if (c.cur && (c.cur->members.size() > 1 || c.cur->leader != id())) return;  // coalitions never switch
  c.dirty = false;
  const auto t0 = std::chrono::steady_clock::now();
  // A solo robot that has not begun its task yet may still switch (see docs/allocation.md).
  c.set_switching(c.cur && !c.cur->started);
  const auto d = c.setup.policy->decide(c.beliefs.snapshot());
  c.set_switching(false);
  out.decision_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  negotiator_->act(d, out);
}

}  // namespace demir::agent
