#pragma once
// The radio emulation: decides, for one message, which robots receive a copy and at what
// simulated time. It is engine- and socket-free so the in-process transport, the ZeroMQ
// transport and a future `demir world` process all make the same decisions.
//
// Determinism: every random draw is a hash of (seed, sender, sequence number, receiver,
// purpose), not a step of a shared generator, so the outcome of a message does not depend on
// the order in which messages from different senders reach the model (socket timing). State
// that depends on order (the bandwidth queue, per-pair delivery order) is kept per sender, and
// one sender's messages always arrive in its own order.
#include <demir/comms/radio_params.hpp>
#include <demir/core/export.hpp>
#include <demir/interfaces/transport.hpp>

#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

namespace demir::comms {

struct Copy {
  std::string receiver;
  double at{0.0};  // s, simulated time from which the receiver may take it
  int copies{1};   // 2 when duplicated
};

struct Outcome {
  std::vector<Copy> deliveries;
  std::uint64_t dropped{0};  // copies lost to range, loss or a full queue
};

class DEMIR_API RadioModel {
 public:
  RadioModel(RadioParams params, std::uint64_t seed);

  // One message from `sender` (its `seq`-th, counting from 0) put on air at `sent_at` with
  // `bytes` of payload, addressed to `receivers` (one for unicast, the rest of the team for a
  // broadcast). Positions are read from `env` at this call.
  Outcome transmit(const std::string& sender, std::uint64_t seq, double sent_at, std::size_t bytes,
                   const std::vector<std::string>& receivers, const TransportEnvironment& env);

  [[nodiscard]] const RadioParams& params() const { return params_; }

  // A uniform draw in [0, 1) that depends only on its arguments.
  [[nodiscard]] static double draw(std::uint64_t seed, const std::string& sender, std::uint64_t seq,
                                   const std::string& receiver, std::uint32_t purpose);

 private:
  struct Sender {
    double busy_until{0.0};                          // s, when the air is free again
    std::deque<std::pair<double, std::size_t>> air;  // (finish time, bytes) not yet on air
    std::size_t queued{0};                           // bytes in `air`
    std::unordered_map<std::string, double> last;    // receiver -> last delivery time
  };
  RadioParams params_;
  std::uint64_t seed_;
  std::unordered_map<std::string, Sender> senders_;
};

}  // namespace demir::comms
