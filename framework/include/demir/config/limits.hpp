#pragma once
// The sizes demir accepts, checked by the loaders (so `demir validate` and `demir run` refuse
// the same inputs, before any work starts) and documented in docs/config.md, "Limits". Each is
// far above what a mission needs and low enough that the work it bounds stays in seconds to
// minutes and the messages carrying it stay under the wire limit (protocol/message.hpp).
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>

namespace demir::limits {

// Tasks of a mission: 10 000 independent tasks validate in well under a second and run in
// seconds (docs/performance.md, "Scaling with the mission's size").
inline constexpr std::size_t kMaxTasks = 100'000;
// Robots of a team (explicit and generated together); also a `generate` entry's count.
inline constexpr std::size_t kMaxRobots = 10'000;
// Simulation steps of a run: time_limit / time_step.
inline constexpr double kMaxSteps = 1e8;
// Bytes of an id (task, robot, object, zone, generated prefix + number) or a capability name:
// every protocol message carries ids, and a status carries a robot's whole task list.
inline constexpr std::size_t kMaxNameBytes = 256;

// What is wrong with a run of time_limit / time_step steps, when it is over kMaxSteps.
[[nodiscard]] inline std::optional<std::string> steps_over_limit(double time_step, double time_limit) {
  const double steps = time_limit / time_step;
  if (!(steps > kMaxSteps)) return std::nullopt;
  char msg[200];
  std::snprintf(msg, sizeof msg, "'time_step' %g s makes %.3g steps up to time_limit %g s; at most %.0f steps are allowed",
                time_step, steps, time_limit, kMaxSteps);
  return std::string(msg);
}

}  // namespace demir::limits
