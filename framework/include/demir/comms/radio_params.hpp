#pragma once
// The knobs of the emulated radio, shared by every transport plugin. Units: metres, seconds,
// bytes, probabilities in [0, 1]. Zero means "off" for every one of them except `queue`.
#include <demir/core/export.hpp>

#include <cstddef>

namespace demir {
class Params;
}

namespace demir::comms {

struct RadioParams {
  double range{0.0};          // m; no delivery between robots farther apart; 0 = unlimited
  double loss{0.0};           // probability a copy is lost at distance 0
  double loss_at_range{-1.0}; // probability at distance = range (linear in between); < 0 = same as loss
  double latency{0.0};        // s, fixed delay of every copy
  double jitter{0.0};         // s, extra delay drawn uniformly from [0, jitter]
  double bandwidth{0.0};      // bytes/s a sender can put on air; 0 = unlimited
  double queue{1048576.0};    // bytes a sender may have waiting for air; more is dropped
  double duplicate{0.0};      // probability a delivered copy arrives twice (for tests)
  std::size_t max_payload{1048576};  // bytes; larger sends are dropped, larger frames malformed

  // Reads whichever of the keys above are present (others keep their defaults); the caller
  // restricts the accepted keys with Params::allow(). Throws InputError on bad values.
  DEMIR_API static RadioParams read(const Params& params);

  // The longest a delivered copy can take, s: latency, the whole jitter, and with a bandwidth a
  // full queue ahead of a largest payload (the sender's order holds a copy back only behind
  // earlier ones, which are bounded by the same).
  [[nodiscard]] DEMIR_API double worst_delay() const;

  // Loss probability of a copy travelling `distance` metres.
  [[nodiscard]] DEMIR_API double loss_at(double distance) const;
};

}  // namespace demir::comms
