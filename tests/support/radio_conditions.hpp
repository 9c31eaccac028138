#pragma once
// A run config moved onto an imperfect radio: zmq_radio with the given latency, jitter, loss and
// duplication, keeping the config's other radio settings (range, endpoint). Used by the radio
// grid test and the reliability sweep (docs/reliability.md).
// `#include "support/radio_conditions.hpp"`, link `demir_test_support`.
#include <demir/config/run_config.hpp>

#include <string>

namespace demir::test {

struct RadioConditions {
  double latency{0.0};    // s
  double jitter{0.0};     // s
  double loss{0.0};       // probability
  double duplicate{0.0};  // probability
  double range{0.0};      // fraction of the arena's diagonal; 0 = the config's own range

  // "latency 0.5 s, jitter 0.5 s, loss 0.3, dup 0.1" (", range 0.5 diagonal" when set)
  [[nodiscard]] std::string label() const;
};

// `config` with its transport replaced by zmq_radio under `conditions`. The agent settings are
// left as they are (the windows derive from the transport: docs/allocation.md, Timing).
RunConfig on_radio(RunConfig config, const RadioConditions& conditions);

}  // namespace demir::test
