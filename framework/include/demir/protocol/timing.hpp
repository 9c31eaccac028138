#pragma once

namespace demir::protocol {

// A message and its answer over a transport whose worst delivery delay is `delay` s, between
// agents that tick every `dt` s: the delay each way plus a tick each way (a message is read at
// the first tick after it is due, and answered then). 0 for instant delivery, where the quiet
// round closes an exchange. The agents' default auction window, and the shortest
// `auction_deadline` validation accepts.
[[nodiscard]] constexpr double round_trip(double delay, double dt) { return delay > 0 ? 2.0 * (delay + dt) : 0.0; }

}  // namespace demir::protocol
