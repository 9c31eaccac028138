#pragma once
// A Transport for protocol tests: delivers every message at once (like `ideal`), except where a
// rule says to drop, duplicate or delay it. Rules see the decoded message, so a test can say
// "lose the first award to r4" precisely. It records what it delivered, and when.
#include <demir/interfaces/transport.hpp>
#include <demir/protocol/codec.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>

namespace demir::test {

class ScriptedTransport final : public Transport {
 public:
  enum class Action { drop, duplicate, delay };
  struct Rule {
    // (message, receiver, simulated now) → does the rule apply?
    std::function<bool(const protocol::Message&, const std::string&, double)> match;
    Action action{Action::drop};
    double delay{0.0};  // s, for Action::delay
    int times{-1};      // how many more times it may apply; -1 = always
  };
  struct Delivery {
    double at;
    std::string to;
    protocol::Message message;
  };

  void add(Rule r) { rules_.push_back(std::move(r)); }
  [[nodiscard]] const std::vector<Delivery>& delivered_log() const { return log_; }
  [[nodiscard]] int applied() const { return applied_; }

  void open(const std::vector<std::string>& robots, const std::vector<std::string>&, const TransportEnvironment& env,
            std::uint64_t) override {
    robots_ = robots;
    env_ = &env;
  }
  void send(const Envelope& e) override {
    ++stats_.sent;
    stats_.bytes_sent += e.payload.size();
    const auto d = protocol::decode(e.payload);
    const double now = env_->now();
    for (const auto& to : robots_) {
      if (to == e.from || (!e.to.empty() && e.to != to)) continue;
      int copies = 1;
      double at = now;
      for (auto& r : rules_) {
        if (r.times == 0 || !d || !r.match(*d.message, to, now)) continue;
        if (r.times > 0) --r.times;
        ++applied_;
        if (r.action == Action::drop) copies = 0;
        if (r.action == Action::duplicate) copies = 2;
        if (r.action == Action::delay) at = now + r.delay;
        break;
      }
      if (copies == 0) ++stats_.dropped;
      for (int i = 0; i < copies; ++i) queue_[to].push_back({at, order_++, Envelope{e.from, e.to, e.payload}});
    }
  }
  std::vector<Envelope> receive(const std::string& robot) override {
    auto& q = queue_[robot];
    std::stable_sort(q.begin(), q.end(), [](const Item& a, const Item& b) { return std::tie(a.at, a.n) < std::tie(b.at, b.n); });
    std::vector<Envelope> out;
    const double now = env_->now();
    auto it = q.begin();
    for (; it != q.end() && it->at <= now + 1e-12; ++it) {
      out.push_back(it->e);
      ++stats_.delivered;
      if (auto d = protocol::decode(it->e.payload)) log_.push_back({now, robot, *d.message});
    }
    q.erase(q.begin(), it);
    return out;
  }
  [[nodiscard]] std::optional<double> next_delivery() const override {
    std::optional<double> best;
    for (const auto& [r, q] : queue_)
      for (const auto& i : q)
        if (!best || i.at < *best) best = i.at;
    return best;
  }
  [[nodiscard]] TransportStats stats() const override { return stats_; }
  void close() override { queue_.clear(); }

 private:
  struct Item {
    double at;
    std::uint64_t n;
    Envelope e;
  };
  std::vector<std::string> robots_;
  const TransportEnvironment* env_{nullptr};
  std::vector<Rule> rules_;
  std::map<std::string, std::vector<Item>> queue_;
  std::vector<Delivery> log_;
  TransportStats stats_;
  std::uint64_t order_{0};
  int applied_{0};
};

// Matchers.
template <class Body>
bool is(const protocol::Message& m) {
  return std::holds_alternative<Body>(m.body);
}

}  // namespace demir::test
