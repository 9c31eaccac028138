#pragma once
// A generated run as the two files `demir run` reads (docs/config.md): mission.yaml and
// config.yaml (`mission: mission.yaml`, the failures in `failures:`). The campaign runs
// exactly these files, so the folder of a failing run reproduces it: `demir run config.yaml`.
#include <demir/campaign/run_spec.hpp>

#include <filesystem>
#include <string>

namespace demir::campaign {

[[nodiscard]] std::string mission_yaml(const RunSpec& spec);
[[nodiscard]] std::string config_yaml(const RunSpec& spec);

// Writes both into `dir` (created); returns the config's path. Throws std::runtime_error when
// a file cannot be written.
std::filesystem::path write_run_files(const RunSpec& spec, const std::filesystem::path& dir);

}  // namespace demir::campaign
