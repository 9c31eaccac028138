#pragma once
// What makes two processes' configs "the same": the world refuses an agent whose hash differs.
#include <demir/config/run_config.hpp>

#include <string>

namespace demir::distributed {

// Hex FNV-1a 64 of the config file's YAML, normalised (comments and layout do not count), with
// its `distributed:` block left out (endpoints and keys differ per host), followed by the
// normalised YAML of the mission file when the config names one. Throws InputError when the
// files cannot be read.
[[nodiscard]] std::string config_hash(const RunConfig& config);

}  // namespace demir::distributed
