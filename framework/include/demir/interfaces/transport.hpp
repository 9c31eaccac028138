#pragma once
// Transport: how robots' agents exchange messages — in-process, or a radio emulated over real
// ZeroMQ sockets. Agents hand it encoded messages (the kernel's wire protocol); the transport
// decides who receives what and when (range, loss, latency, bandwidth).
// The runner calls deliver-side functions with simulated time; units: seconds, metres, bytes.
#include <demir/core/geometry.hpp>
#include <demir/interfaces/payload.hpp>
#include <demir/plugin/plugin.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace demir {

struct Envelope {
  std::string from;     // sender robot id
  std::string to;       // receiver robot id; "" = broadcast to every robot in range
  Payload payload;      // encoded message bytes, shared by the copies of one send
};

struct TransportStats {
  std::uint64_t sent{0};        // envelopes accepted by send()
  std::uint64_t bytes_sent{0};  // payload bytes accepted by send()
  std::uint64_t delivered{0};   // envelopes handed to a receiver (a broadcast counts per receiver)
  std::uint64_t dropped{0};     // lost to range, loss or a full queue
  std::uint64_t malformed{0};   // refused on arrival as not decodable
};

// What the transport may ask of the world: positions for range and loss, and the clock.
// A robot without a position (nullopt: failed, or not in the world) is off the air: the radio
// model drops every copy to or from it.
class TransportEnvironment {
 public:
  virtual ~TransportEnvironment() = default;
  [[nodiscard]] virtual std::optional<Vec2> position(const std::string& robot) const = 0;
  [[nodiscard]] virtual double now() const = 0;  // s, simulated
  // A number that changes whenever a position may have changed, so a transport may read them
  // once per value instead of once per receiver of every message; 0 (the default) = unknown,
  // ask every time.
  [[nodiscard]] virtual std::uint64_t placement() const { return 0; }
};

class DEMIR_API Transport : public Plugin {
 public:
  static constexpr plugin::Kind kind = plugin::Kind::transport;
  ~Transport() override;

  // Creating a transport must not touch the network (validation creates one to check its
  // parameters and read max_delivery_delay()); open() does.
  // Opens endpoints for the robots whose agents run in this process. `robots` lists every robot
  // of the team (for broadcast); `local` those attached here.
  virtual void open(const std::vector<std::string>& robots, const std::vector<std::string>& local,
                    const TransportEnvironment& env, std::uint64_t seed) = 0;
  virtual void send(const Envelope& message) = 0;
  // Messages for `robot` due by env.now(), in per-sender order.
  virtual std::vector<Envelope> receive(const std::string& robot) = 0;
  // The same without copies: the envelopes as the transport holds them, a broadcast's receivers
  // sharing one (the runner's path; on big teams every broadcast reaches hundreds of robots).
  // The default wraps receive().
  virtual std::vector<std::shared_ptr<const Envelope>> receive_shared(const std::string& robot) {
    auto got = receive(robot);
    std::vector<std::shared_ptr<const Envelope>> out;
    out.reserve(got.size());
    for (auto& e : got) out.push_back(std::make_shared<const Envelope>(std::move(e)));
    return out;
  }
  // The same as pointers into the transport's own envelopes, without a reference count per
  // delivery (the runner's path: every robot reads every broadcast, and each copy of a shared
  // pointer is an atomic add and subtract). Valid until the next receive call or close().
  // `hold` keeps alive what the pointers point to where a transport needs it; the default
  // fills it with receive_shared()'s result.
  virtual void receive_view(const std::string& robot, std::vector<const Envelope*>& out,
                            std::vector<std::shared_ptr<const Envelope>>& hold) {
    hold = receive_shared(robot);
    out.clear();
    for (const auto& e : hold) out.push_back(e.get());
  }
  // The longest a delivered message can take from send() until it is receivable, s simulated:
  // latency, jitter, time waiting for the air, retransmissions; 0 = at the instant it is sent.
  // A copy not there by then never comes. The agents derive their negotiation windows (auction,
  // award, join) from it (docs/allocation.md, Timing), and validate refuses an
  // agent.auction_deadline shorter than it. Plugin ABI 6.
  [[nodiscard]] virtual double max_delivery_delay() const { return 0.0; }
  // The farthest a message travels, m, between sender and receiver; +inf (the default) = to every
  // robot wherever it is. Agents relay what they hear when it is shorter than the arena's
  // diagonal (docs/allocation.md, Partial connectivity). Plugin ABI 9.
  [[nodiscard]] virtual double range() const { return std::numeric_limits<double>::infinity(); }
  // Simulated time of the next message still in flight, nullopt when nothing is.
  [[nodiscard]] virtual std::optional<double> next_delivery() const = 0;
  [[nodiscard]] virtual TransportStats stats() const = 0;
  // Shuts down; messages still in flight are dropped and counted.
  virtual void close() = 0;

  // Test seam for transports with a wire: puts `bytes` on the wire as if `robot`'s endpoint had
  // sent them, so they go through the real decoding path (a bad frame must end up counted in
  // stats().malformed, never crash). Returns false when the transport has no wire.
  virtual bool inject_raw(const std::string& robot, const std::string& bytes) {
    (void)robot;
    (void)bytes;
    return false;
  }
};

}  // namespace demir
