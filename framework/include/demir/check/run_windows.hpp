#pragma once
// The checker's windows for a run, from the run's own agent and transport settings: how long the
// agents' rules allow before a failure is noticed and a duplicate resolved. One rule for
// `demir campaign` and every test that checks a run.
#include <demir/check/invariants.hpp>
#include <demir/config/run_config.hpp>
#include <demir/core/export.hpp>

namespace demir::check {

// For a run of `config` whose transport delivers within `delay` s: a member's failure is noticed
// within the failure detector's longest timeout (failure_timeout, or FailureDetector's cap over a
// radio that loses or limits range) + delay + two ticks, plus a heartbeat of slack; a failing
// member's last confirmation may be `delay` s in flight, and over a radio that loses the leader
// may credit a member that said it was done and then failed for as long as noticing the failure
// takes (it waits for the other members' repeated confirmations). Over a radio that loses,
// duplicates or delays, a duplicate may last as long as noticing a failure takes.
DEMIR_API InvariantOptions run_windows(const RunConfig& config, double delay);
// The same with the worst delay of the config's radio parameters (zmq_radio's knobs; another
// transport is taken as instant).
DEMIR_API InvariantOptions run_windows(const RunConfig& config);

}  // namespace demir::check
