#include "context.hpp"

#include <demir/protocol/codec.hpp>
#include <demir/protocol/timing.hpp>

#include <algorithm>
#include <cmath>

namespace demir::agent {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// FNV-1a: the same seed on every platform, unlike std::hash.
std::uint64_t seed_of(std::uint64_t seed, const std::string& id) {
  std::uint64_t h = 1469598103934665603ull ^ seed;
  for (const unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  return h;
}
// Each task's plugin of one kind as loaded, by task index (null: none).
template <class T>
std::vector<const T*> by_task(const AgentSetup& setup, const std::map<std::string, std::shared_ptr<T>>& loaded) {
  std::vector<const T*> out;
  for (const auto& t : setup.mission->tasks()) {
    const auto it = loaded.find(t.type);
    out.push_back(it == loaded.end() ? nullptr : it->second.get());
  }
  return out;
}
// Over a radio that delays (a real one, which also loses), every heartbeat: the failure
// detector's estimate of the loss needs the samples, and a third of the timeout would leave room
// for two lost keepalives only (docs/allocation.md, Timing).
double keepalive_of(const AgentSetup& setup) {
  if (setup.config.periodic_statuses || setup.delivery_delay > 0) return setup.config.heartbeat_period;
  return std::max(setup.config.heartbeat_period, setup.config.failure_timeout / 3.0);
}
}  // namespace

class Context::Oracle final : public selection::CostOracle {
 public:
  explicit Oracle(const Context& c) : c_(c) {}
  [[nodiscard]] double cost(int task) const override {
    if (c_.cur && c_.cur->task == task) return c_.remaining(*c_.cur);
    if (!c_.affordable(task)) return kInf;
    // Weighing a switch: the alternative is to drop the current task and go from here.
    if (switching) return c_.barred_now(task) ? kInf : c_.cost_from(task, c_.state.pose);
    return c_.my_cost(task);
  }
  bool switching{false};
  [[nodiscard]] double join_cost(int task) const override {
    return c_.barred_now(task) ? kInf : c_.cost_from(task, c_.state.pose);
  }

 private:
  const Context& c_;
};

Context::Context(AgentSetup s)
    : setup(std::move(s)),
      type_of(by_task(setup, setup.task_types)),
      cost_function_of(by_task(setup, setup.cost_functions)),
      oracle_(std::make_unique<Oracle>(*this)),
      view(setup.mission->scenario, setup.spatial),
      beliefs(*setup.mission, *setup.team, setup.spec.id, *oracle_, setup.team_index),
      fit(*setup.mission, beliefs, type_of),
      relayer(beliefs.robot_count(),
              relay_hops(setup.config.relay_hops, setup.team->robots.size(), setup.radio_range,
                         setup.mission->scenario.arena.norm()),
              2.0 * keepalive_of(setup) + setup.delivery_delay, setup.config.failure_timeout),
      detector(beliefs.robot_count(), setup.config.failure_timeout, keepalive_of(setup), path_delay()),
      rng_(seed_of(setup.seed, setup.spec.id)),
      cost_memo_(type_of.size()) {
  if (setup.spec.start) state.pose = *setup.spec.start;
  // A radio that does not reach across the arena: silence mostly means out of range, relayed or
  // not (two robots have nobody to relay through, and must still meet at their task: campaign
  // seed 1, run6169).
  beliefs.snapshot().unheard_count = setup.radio_range < setup.mission->scenario.arena.norm();
}

Context::~Context() = default;

void Context::set_switching(bool on) { oracle_->switching = on; }

double Context::keepalive_period() const { return keepalive_of(setup); }

double Context::retry_delay() {
  // Spread over more than an auction's window: over a radio that delays, robots that each need
  // the other retried within one window of each other forever, each bound to its own auction
  // (campaign seed 1, run753). With instant delivery the window is 0: a heartbeat, as before.
  const double slot = setup.config.heartbeat_period + auction_window();
  return slot * (0.5 + std::uniform_real_distribution<double>(0.0, 1.0)(rng_));
}

void Context::send(const std::string& to, protocol::Body body, Outbox& out) {
  protocol::Message m;
  m.sender = id();
  m.seq = ++seq;
  m.time = now;
  m.body = std::move(body);
  if (const int r = to.empty() || !relayer.on() ? -1 : beliefs.robot_index(to); r >= 0 && !relayer.neighbour(r, now)) {
    // Not heard directly of late: out of range, maybe; every robot passes it on, addressed.
    send("", protocol::Relay{protocol::encode(m), to, 1}, out);
    return;
  }
  if (to.empty()) {
    m.cast = ++cast;
    last_broadcast = now;
  }
  out.messages.push_back({to, std::move(m)});
}

void Context::emit(Event e, Outbox& out) {
  e.t = now;
  out.events.push_back(std::move(e));
}

double Context::round_trip() const { return protocol::round_trip(path_delay(), dt); }

double Context::path_delay() const {
  return setup.delivery_delay * (relayer.on() ? static_cast<double>(relayer.max_hops()) : 1.0);
}

// agent.auction_deadline when set; else, over a radio that delays, long enough for the announce
// to reach every bidder and its bid to come back; else 0 (the quiet round closes it: with
// instant delivery every bid is in by then). Over a radio that also loses, an announce and its
// bid both arrive with (1 - loss)^2; the announce is repeated every heartbeat (repeat_announces),
// and the window leaves room for as many repeats as bring 99 % of the bids in.
double Context::auction_window() const {
  if (setup.config.auction_deadline > 0) return setup.config.auction_deadline;
  const double rt = round_trip();
  if (rt <= 0) return 0.0;
  const double miss = 1.0 - std::pow(1.0 - detector.team_loss(), 2.0);
  if (miss <= 0) return rt;
  const double repeats = std::ceil(std::log(0.01) / std::log(std::min(miss, 0.99))) - 1.0;
  return rt + setup.config.heartbeat_period * std::clamp(repeats, 0.0, 10.0);
}

std::string leader_of(const std::string& auctioneer, const std::vector<std::string>& members) {
  if (std::find(members.begin(), members.end(), auctioneer) != members.end()) return auctioneer;
  return members.empty() ? std::string() : *std::min_element(members.begin(), members.end());
}

Commitment* Context::commitment(int t) {
  if (cur && cur->task == t) return &*cur;
  if (next && next->task == t) return &*next;
  return nullptr;
}

void Context::commit(int t, const std::string& auctioneer, std::uint64_t auction, std::vector<std::string> members,
                     double cost, bool as_next) {
  Commitment c;
  c.task = t;
  c.auctioneer = auctioneer;
  c.auction = auction;
  c.since = now;
  c.leader = leader_of(auctioneer, members);
  if (c.leader == id()) led.insert(t);
  c.members = std::move(members);
  c.cost = cost;
  const auto& tk = task(t);
  if (const TaskType* type = type_of[static_cast<std::size_t>(t)]) {
    c.exec = std::make_unique<Executor>(*type, tk, setup.spec, view, c.members);
    c.exec->mutable_task().slots = fit.slots(t);
  }
  if (as_next) {
    next = std::move(c);
    return;
  }
  cur = std::move(c);
  beliefs.set_commitment(beliefs.snapshot().self, t);
  dirty = true;
}

void Context::finish_current() {
  if (!cur) return;
  const Commitment* current = &*cur;
  drop_commitments([current](const Commitment& c) { return &c == current; });
  dirty = true;
}

}  // namespace demir::agent
