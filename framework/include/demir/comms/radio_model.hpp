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

// The same by robot index (RadioModel::intern), for transports on their hot path: no string is
// hashed, compared or copied per message.
struct IndexedCopy {
  std::uint32_t receiver{0};
  double at{0.0};
  int copies{1};
};
struct IndexedOutcome {
  std::vector<IndexedCopy> deliveries;
  std::uint64_t dropped{0};
};

class DEMIR_API RadioModel {
 public:
  RadioModel(RadioParams params, std::uint64_t seed);

  // One message from `sender` (its `seq`-th, counting from 0) put on air at `sent_at` with
  // `bytes` of payload, addressed to `receivers` (one for unicast, the rest of the team for a
  // broadcast). Positions are read from `env` at this call.
  Outcome transmit(const std::string& sender, std::uint64_t seq, double sent_at, std::size_t bytes,
                   const std::vector<std::string>& receivers, const TransportEnvironment& env);

  // The index of `robot`, given on its first mention and fixed from then on. Decisions are the
  // same whichever API names the robots (draws hash the names, not the indices).
  std::uint32_t intern(const std::string& robot);
  [[nodiscard]] const std::string& name(std::uint32_t robot) const { return names_[robot]; }
  // transmit() by index; `out` is cleared and refilled, so its storage is reused.
  void transmit(std::uint32_t sender, std::uint64_t seq, double sent_at, std::size_t bytes,
                const std::vector<std::uint32_t>& receivers, const TransportEnvironment& env, IndexedOutcome& out);

  [[nodiscard]] const RadioParams& params() const { return params_; }

  // A uniform draw in [0, 1) that depends only on its arguments.
  [[nodiscard]] static double draw(std::uint64_t seed, const std::string& sender, std::uint64_t seq,
                                   const std::string& receiver, std::uint32_t purpose);

 private:
  struct Sender {
    double busy_until{0.0};                          // s, when the air is free again
    std::deque<std::pair<double, std::size_t>> air;  // (finish time, bytes) not yet on air
    std::size_t queued{0};                           // bytes in `air`
    std::vector<double> last;                        // by receiver index: last delivery time
  };
  [[nodiscard]] double draw(std::uint32_t sender, std::uint64_t seq, std::uint32_t receiver, std::uint32_t purpose) const;
  RadioParams params_;
  std::uint64_t seed_;
  std::vector<std::string> names_;             // by index
  std::vector<std::uint64_t> name_hashes_;     // FNV-1a of each name, for the draws
  std::unordered_map<std::string, std::uint32_t> index_;
  std::vector<Sender> senders_;                // by index
  std::vector<std::uint32_t> scratch_;         // receivers of a by-name transmit
  IndexedOutcome scratch_out_;
};

}  // namespace demir::comms
