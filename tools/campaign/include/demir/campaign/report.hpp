#pragma once
// What a campaign writes (docs/reliability.md): campaign.csv, one row per run (its parameters,
// how it ended, the oracle's verdict, the violations), summary.json, and the table by
// condition that `demir campaign` prints.
#include <demir/campaign/checked_run.hpp>
#include <demir/campaign/run_spec.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace demir::campaign {

struct Campaign {
  std::uint64_t seed{0};
  int jobs{1};
  double elapsed_s{0.0};
  std::vector<RunSpec> specs;
  std::vector<RunOutcome> outcomes;  // by index, as specs
};

// The violation's name: the text before its first ':'.
[[nodiscard]] std::string violation_name(const std::string& violation);

void write_csv(const Campaign& c, const std::filesystem::path& file);
[[nodiscard]] nlohmann::ordered_json summary(const Campaign& c);
// Runs, achievable, achieved and runs with violations per condition (world/radio/failures),
// then per violation name.
[[nodiscard]] std::string table(const Campaign& c);

}  // namespace demir::campaign
