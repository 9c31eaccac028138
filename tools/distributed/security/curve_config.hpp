#pragma once
// The run config's `distributed.curve` block (docs/distributed.md, "Security"):
//
//   distributed:
//     curve:
//       world_secret_key: keys/world.key   # read by the world only
//       world_public_key: keys/world.pub   # read by the world and every agent
//       robot_keys_dir: keys               # DIR/<robot>.pub for every robot of the team, or
//       robots: {r1: keys/r1.pub, ...}     # one public key file per robot (exactly one of the two)
//
// Paths are relative to the config file's folder. Each process reads only the files it needs,
// so an agent's machine never holds the world's secret key or other robots' files.
#include "security/curve_key.hpp"

#include <demir/config/params.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace demir::distributed {

// What the world needs: its key pair, and the robots allowed to join with their public keys.
struct WorldCurve {
  CurveKeyPair world;
  std::map<std::string, CurveKey> robots;  // robot id → public key, one entry per team robot
};

// What one agent needs: the world's public key and its own pair.
struct AgentCurve {
  CurveKey world_public;
  CurveKeyPair own;
};

// Both return nullopt when `distributed` has no `curve` block (CURVE off). They check the
// block's shape (FILE:LINE:COL errors), load the key files they need (errors at the config
// value naming the file), and throw InputErrors listing every problem.
//
// The world: every robot of `team` must have a public key, `robots` may name no other robot, no
// two principals may share a key, and world_public_key must be the public half of
// world_secret_key.
[[nodiscard]] std::optional<WorldCurve> read_world_curve(const Params& distributed, const std::vector<std::string>& team);

// An agent: its secret key is `key_file` when given (relative to the current directory, as
// command-line paths are), else `<robot_keys_dir>/<robot>.key`, else the robot's `robots:` entry
// with the extension `.key`. Its public key is derived from the secret.
[[nodiscard]] std::optional<AgentCurve> read_agent_curve(const Params& distributed, const std::string& robot,
                                                         const std::optional<std::filesystem::path>& key_file = {});

// The secret key file an agent uses by default (see above); nullopt when CURVE is off.
[[nodiscard]] std::optional<std::filesystem::path> default_agent_key_file(const Params& distributed,
                                                                          const std::string& robot);

}  // namespace demir::distributed
