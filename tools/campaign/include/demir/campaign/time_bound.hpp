#pragma once
// The time by which a generated run's mission must be achieved when it is achievable
// (docs/reliability.md, "The time bound"). It is the run's time limit, so a run that reaches
// its limit while the mission is still achievable has broken the bound.
//
// The bound is a serial schedule with generous allowances: after the last failure and its
// detection, the team does the tasks one at a time, each after a trip across the arena by the
// slowest robot and a whole negotiation, and then it is doubled:
//
//   B = 2 * (F + T_fail + sum_i (d_i + diag / v_min + N)),   N = 3 * H + 6 * D + 2 s
//
// F the last failure time (0 without failures), T_fail the failure timeout, d_i the tasks'
// durations, diag the arena's diagonal (0 in a world without space), v_min the slowest robot's
// speed, H the heartbeat period and D the radio's worst delay of one copy (latency + jitter).
// Any schedule that respects precedence and runs one task at a time fits in the sum, so only a
// stalled allocation, not a slow one, reaches B.
#include <demir/campaign/run_spec.hpp>

namespace demir::campaign {

[[nodiscard]] double time_bound(const RunSpec& spec);

}  // namespace demir::campaign
