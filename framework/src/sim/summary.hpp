#pragma once
// summary.json (docs/events.md): the run's result, its traffic and each robot's statistics.
#include "failure_schedule.hpp"
#include "team_stats.hpp"

#include <demir/sim/runner.hpp>

#include <string>
#include <vector>

namespace demir::sim {

struct SummaryInput {
  const RunResult& result;
  bool incomplete;  // an error stopped the run
  const std::vector<std::string>& ids;  // by agent index
  const TeamStats& stats;
  const FailureSchedule& failures;
  const std::vector<std::string>& lost;  // by agent index: why its agent was lost, "" if it was not
  std::uint64_t seed;
  const std::vector<double>* decision_us;  // null: left out (deterministic summary)
};

[[nodiscard]] std::string summary_json(const SummaryInput& in);

}  // namespace demir::sim
