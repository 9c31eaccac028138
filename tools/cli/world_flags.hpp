#pragma once
// The flags `demir world` and `demir launch` share: launch hands each of them on to the world
// process it starts, so the two must agree on names, defaults and meaning.
#include "command.hpp"

#include <memory>
#include <string>

namespace demir::cli {

struct WorldFlags {
  std::string config;
  std::string out{"out"};
  std::string seed;  // empty: the config's (seed_flag() reads it)
  bool quiet{false};
  bool deterministic{false};
  bool overwrite{false};  // replace demir's files in a folder demir did not mark (output_folder.hpp)
  double wait{30.0};     // s the world waits for every agent to join
  double timeout{5.0};   // s an agent has to answer a request
  double realtime{0.0};  // simulated time at most this many times wall time; 0 = as fast as possible
  double traj{0.5};      // s between trajectory rows
  bool insecure{false};  // bind a non-loopback endpoint without CURVE (bind_exposure.hpp)
};

// Declares the shared flags on `cmd`; the returned object holds their values once parsed.
inline std::shared_ptr<WorldFlags> add_world_flags(CLI::App* cmd) {
  auto f = std::make_shared<WorldFlags>();
  cmd->add_option("CONFIG", f->config, "Run config (YAML)")->required();
  cmd->add_option("--out", f->out, "Output folder (default: out)");
  cmd->add_flag("--overwrite", f->overwrite, "Replace demir's output files in --out even if an earlier demir did not write them");
  cmd->add_option("--seed", f->seed, "Seed, overriding the config's");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress or join lines on stderr (errors and refused peers still)");
  cmd->add_flag("--deterministic-summary", f->deterministic, "Leave wall-clock decision timings out of summary.json");
  cmd->add_option("--wait-agents", f->wait, "Seconds the world waits for every robot's agent to join (default 30)");
  cmd->add_option("--agent-timeout", f->timeout, "Seconds an agent has to answer a request before it is dead (default 5)");
  cmd->add_option("--realtime-factor", f->realtime, "Run simulated time at most this many times wall time (0: as fast as possible)");
  cmd->add_option("--trajectory-period", f->traj, "Seconds between trajectory rows (0: every step)");
  cmd->add_flag("--insecure", f->insecure,
                "Allow binding an endpoint other hosts can reach without CURVE (docs/reliability.md, Security model)");
  return f;
}

}  // namespace demir::cli
