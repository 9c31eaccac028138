#pragma once
// distributed.json: what the world's control server counted during a run (docs/distributed.md).
// A separate file, so that summary.json stays byte-identical to `demir run`'s.
#include <demir/distributed/control_stats.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace demir::distributed {

void write_report(const std::filesystem::path& file, const std::string& endpoint, const std::vector<std::string>& robots,
                  const ControlStats& stats);

}  // namespace demir::distributed
