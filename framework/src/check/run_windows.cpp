#include <demir/check/run_windows.hpp>

#include <demir/agent/failure_detector.hpp>
#include <demir/comms/radio_params.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace demir::check {

namespace {
std::optional<comms::RadioParams> radio_of(const RunConfig& config) {
  try {
    return comms::RadioParams::read(config.transport.params);
  } catch (const std::exception&) {
    return std::nullopt;  // not the radio's knobs (a transport of its own)
  }
}
}  // namespace

InvariantOptions run_windows(const RunConfig& config, double delay) {
  const auto radio = radio_of(config);
  // A range shorter than the arena's diagonal loses what goes to robots out of it.
  const double diagonal = config.mission.scenario.arena.norm();
  const bool loses = radio && (radio->loss > 0 || radio->loss_at_range > 0 || (radio->range > 0 && radio->range < diagonal));
  const double presumption = loses ? agent::FailureDetector::kMaxTimeoutFactor * config.agent.failure_timeout
                                   : config.agent.failure_timeout;
  InvariantOptions o;
  o.detection_window = presumption + config.agent.heartbeat_period + delay + 2 * config.time_step;
  // A member that said its share was done and then failed is credited once the others' done
  // arrive: over a radio that loses, a lost one is repeated each heartbeat, for as long as the
  // leader does not presume the failed member failed (campaign seed 9, run1842).
  o.credit_grace = loses ? o.detection_window : delay;
  if (delay > 0 || loses || (radio && radio->duplicate > 0)) o.duplicate_window = std::max(o.duplicate_window, o.detection_window);
  return o;
}

InvariantOptions run_windows(const RunConfig& config) {
  const auto radio = radio_of(config);
  return run_windows(config, radio ? radio->worst_delay() : 0.0);
}

}  // namespace demir::check
