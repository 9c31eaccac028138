#include <demir/campaign/time_bound.hpp>

#include <algorithm>
#include <cmath>

namespace demir::campaign {

double time_bound(const RunSpec& s) {
  double slowest = 0;
  for (const auto& r : s.robots) slowest = slowest > 0 ? std::min(slowest, r.max_speed) : r.max_speed;
  const double trip = s.spatial() && slowest > 0 ? std::hypot(s.arena_x, s.arena_y) / slowest : 0.0;
  const double negotiation = 3.0 * s.heartbeat_period + 6.0 * s.radio.max_delay() + 2.0;
  double serial = 0;
  for (const auto& t : s.tasks) serial += t.duration + trip + negotiation;
  const double last_failure = s.failures.empty() ? 0.0 : s.failures.back().at;
  return 2.0 * (last_failure + s.failure_timeout + serial);
}

}  // namespace demir::campaign
