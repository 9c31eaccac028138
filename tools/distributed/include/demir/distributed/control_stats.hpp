#pragma once
// What the world's control server refused or gave up on during a run; written to
// distributed.json (docs/distributed.md) and read by tests.
#include <cstdint>
#include <string>
#include <vector>

namespace demir::distributed {

struct DeadAgent {
  std::string robot;
  double t{0.0};       // s, simulated time of the request it did not answer
  std::string reason;  // timed out | unreachable
};

struct ControlStats {
  std::uint64_t malformed{0};       // control frames refused: oversized, not protobuf, unknown version, no body, wrong kind
  std::uint64_t refused_hellos{0};  // joins refused: another protocol version, config mismatch (a wrong proof), unknown robot, robot already joined, run already begun
  std::uint64_t unbound{0};         // frames other than Hello from a connection that is no robot
  std::uint64_t stale{0};           // replies to a request that is no longer awaited
  std::uint64_t spoofed{0};         // outbox messages whose sender is not the connection's robot
  std::uint64_t bad_payloads{0};    // outbox messages the kernel codec refused
  // CURVE on (docs/distributed.md, "Security"): Hellos claiming a robot other than the owner of
  // the connection's key, and handshakes the ZAP handler refused (a key not in the set).
  bool curve{false};
  std::uint64_t spoofed_hellos{0};
  std::uint64_t curve_refused{0};
  // Log lines about the above held back by the rate limit (log_limiter.hpp).
  std::uint64_t log_lines_suppressed{0};
  // Bytes of the largest control frame read and written: the headroom under the frame limit.
  std::uint64_t largest_frame_received{0};
  std::uint64_t largest_frame_sent{0};
  std::vector<DeadAgent> dead;
};

}  // namespace demir::distributed
