#pragma once
// What makes two processes' configs "the same": the world admits only an agent that proves it
// holds the same digest (hello_proof.hpp). The digest is the join's shared key, so it is never
// sent or printed by the world.
#include <demir/config/run_config.hpp>

#include <string>

namespace demir::distributed {

// BLAKE2b-256 (libsodium crypto_generichash, 32 raw bytes) of the config file's YAML, normalised
// (comments and layout do not count), with its `distributed:` block left out (endpoints and
// keys differ per host), followed by the normalised YAML of the mission file when the config
// names one. Throws InputError when the files cannot be read.
[[nodiscard]] std::string config_digest(const RunConfig& config);

// The same digest in hex (64 characters), for people and tests.
[[nodiscard]] std::string config_hash(const RunConfig& config);

}  // namespace demir::distributed
