#pragma once
// PSPLIB → demir (docs/psplib.md): one robot per unit of each renewable resource's capacity,
// with capability `R<k>` for resource k, ids `r<k>_<u>`; job j becomes task `j<j>` of type
// `work` (relinfo `duration`), with one slot of r_jk robots with capability R<k> for each
// resource it requests, and deps from the successor lists. The dummy source and sink are
// dropped and their arcs rewired. The world is `abstract`: only time and resources matter.
#include <demir/config/run_config.hpp>
#include <demir/mission/mission.hpp>
#include <demir/mission/team.hpp>
#include <demir/psplib/instance.hpp>

#include <cstdint>
#include <string>

namespace demir::psplib {

struct ConversionOptions {
  std::uint64_t seed{1};
  // s; one PSPLIB period is one simulated second. A step of one period loses nothing: durations
  // are whole periods, and a coalition formed at an instant starts at it (Agent::wants_step).
  double time_step{1.0};
  double time_limit{0.0};   // s; 0 = ten times the instance's horizon
  std::string selection{"dptss"};
  // The agents' traffic rules written into `agent:` (docs/allocation.md): "lean" = delta
  // statuses and deferred announces; "legacy" = a Status every heartbeat and simultaneous
  // announces, as before issue 4's scaling work (for comparisons). The same default as the
  // `demir import psplib` and `demir bench psplib` commands.
  std::string traffic{"lean"};
};

struct Converted {
  Mission mission;  // indexed
  Team team;
};

Converted convert(const Instance& instance);
// The run config of an instance, built directly (`demir bench psplib` runs hundreds: reading
// each back from YAML text was a twentieth of the benchmark). The same run as its YAML text
// gives (tests/psplib, RunConfigEqualsItsYaml).
RunConfig run_config(const Instance& instance, const ConversionOptions& options = {});
// That config as YAML (docs/config.md), the mission inline, as `demir import psplib` writes it.
std::string run_config_yaml(const Instance& instance, const ConversionOptions& options = {});

}  // namespace demir::psplib
