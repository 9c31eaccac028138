#pragma once
// Relaying (docs/allocation.md, Partial connectivity). Over a radio whose range is shorter than
// the arena's diagonal, a robot passes on, once, every message it hears for the first time, so
// what robots say crosses a team connected only over hops: flooding with duplicate suppression
// (a message is identified by its original sender and number, so each robot sends each one at
// most once more, whatever the paths), bounded by a hop limit and an age limit. A unicast to a
// robot not heard directly of late travels the same way, addressed.
#include <demir/protocol/message.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace demir::agent {

class Relayer {
 public:
  // `max_hops` 0: relaying off. `neighbour_window`: s since a robot was last heard directly
  // within which a unicast goes to it directly. `max_age`: s after it was sent beyond which a
  // message is not passed on (its news is stale, and what is still true is said again).
  Relayer(std::size_t robots, std::uint32_t max_hops, double neighbour_window, double max_age);

  [[nodiscard]] bool on() const { return max_hops_ > 0; }
  [[nodiscard]] std::uint32_t max_hops() const { return max_hops_; }

  // `message` (encoded as `bytes`), heard for the first time `hops` relays after it was sent
  // (0: directly), addressed to `to` ("" = everyone): the relay to broadcast for it, if any.
  // Unicasts heard directly are never passed on: they reached their addressee.
  [[nodiscard]] std::optional<protocol::Relay> pass_on(const protocol::Message& message, std::string bytes,
                                                       const std::string& to, std::uint32_t hops,
                                                       const std::string& self, double now) const;

  void heard_directly(int robot, double now) { last_direct_[static_cast<std::size_t>(robot)] = now; }
  // Whether a unicast to `robot` goes directly (else it is relayed, addressed to it).
  [[nodiscard]] bool neighbour(int robot, double now) const {
    return !on() || now - last_direct_[static_cast<std::size_t>(robot)] <= neighbour_window_;
  }

 private:
  std::uint32_t max_hops_;
  double neighbour_window_, max_age_;
  std::vector<double> last_direct_;  // by robot index; -inf: never
};

// The hop limit of agent.relay_hops (-1: unset) for a team of `robots` over a radio reaching
// `range` m in an arena whose diagonal is `diagonal` m: unset, relaying is on only when the range
// is shorter than the diagonal, with as many hops as a chain across the arena needs plus one
// (⌈diagonal / range⌉ + 1), no more than the team has robots to pass through, at most 16.
[[nodiscard]] std::uint32_t relay_hops(int configured, std::size_t robots, double range, double diagonal);

}  // namespace demir::agent
