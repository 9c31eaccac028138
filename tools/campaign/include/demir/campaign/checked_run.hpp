#pragma once
// One run of a campaign, checked: its files written, read back as `demir run` reads them, run
// through the simulation runner, and its events.jsonl checked by the invariant checker and the
// achievability oracle.
#include <demir/campaign/oracle.hpp>
#include <demir/campaign/run_spec.hpp>
#include <demir/plugin/loader.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace demir::campaign {

struct RunOutcome {
  bool achieved{false};
  std::string reason;
  double end_time{0.0}, completion_time{0.0};
  std::size_t tasks_total{0}, tasks_achieved{0};
  std::uint64_t messages{0};
  Achievability oracle;
  // Each "name: explanation". Names: the checker's invariants (line of events.jsonl in the
  // explanation), the oracle's (oracle.hpp), and `error` when the run could not be made at all
  // (its config refused, a plugin missing: a generator or a loader bug).
  std::vector<std::string> violations;
  double wall_s{0.0};

  [[nodiscard]] bool ok() const { return violations.empty(); }
};

// Runs `spec` in `dir` (emptied first), where its config, mission and outputs stay. Never throws.
[[nodiscard]] RunOutcome checked_run(const RunSpec& spec, const std::filesystem::path& dir, PluginLoader& loader);

}  // namespace demir::campaign
