#pragma once
// A run config: which mission, which team, which plugins with which parameters, and the clock.
// Read from YAML by load_run_config(); documented field by field in docs/config.md.
#include <demir/config/params.hpp>
#include <demir/mission/mission.hpp>
#include <demir/mission/team.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace demir {

class PluginLoader;

// A plugin chosen by id, with its parameter block.
struct PluginChoice {
  std::string id;
  Params params;
  SourceLocation where;
};

// The agents' protocol timing (Sec. IV-C precaution routines). Simulated seconds.
struct AgentConfig {
  double auction_deadline{0.0};    // s after announcement; 0 = close when the round is quiet
  SourceLocation auction_deadline_where;  // where it was written, if it was
  double heartbeat_period{1.0};    // s between status broadcasts
  double failure_timeout{5.0};     // s of silence after which a robot is presumed failed (longer under loss: FailureDetector)
  double switch_margin{0.2};       // relative cost gain needed to yield a task for another
  // Traffic rules (docs/allocation.md): `statuses: periodic` (a Status every heartbeat) rather
  // than delta; `defer_announce: true` defers a fresh announce to a lower-id free robot.
  bool periodic_statuses{false};
  bool defer_announce{false};
  // Relaying (docs/allocation.md, Partial connectivity): how many robots a message may go
  // through; -1 (unset) = as many as the team needs when the radio's range is shorter than the
  // arena's diagonal, else none; 0 = never relay.
  int relay_hops{-1};
};

// `failures:` (docs/config.md): robot `robot` stops for good at simulated time `at`. An
// experiment condition, not part of the mission: `demir run --fail R@T` adds to this list.
struct FailureSpec {
  std::string robot;
  double at{0.0};  // s
  SourceLocation where;
};

struct RunConfig {
  std::string source_file;
  std::string name;
  Mission mission;
  Team team;
  PluginChoice world{"kinematic", {}, {}};
  PluginChoice transport{"ideal", {}, {}};
  PluginChoice tie_break{"gpr", {}, {}};
  std::string selection{"dptss"};  // dptss | greedy | random
  Params selection_params;
  std::map<std::string, PluginChoice> cost_functions;  // task type id → cost function override
  std::map<std::string, Params> task_type_params;     // task type id → its parameters
  AgentConfig agent;
  std::vector<FailureSpec> failures;  // in file order
  // `distributed:` as written: read and validated by the distributed tools (demir world/agent),
  // so the kernel stays ignorant of ZeroMQ. Only "is a mapping" is checked here.
  Params distributed;
  std::uint64_t seed{1};
  double time_step{0.05};   // s, simulation step
  double time_limit{3600};  // s, simulated
  // Livelock and output bounds (docs/config.md, docs/allocation.md "Livelock").
  int max_task_failures{8};       // task_failed events of one task after which it is unachievable
  double stall_timeout{300};      // s, simulated, without progress after which the run has stalled
  double max_event_log_mb{512};   // MB (10^6 bytes) of events.jsonl after which the run stops
};

// Parses and validates a run config (and the mission it includes) from a file. Throws
// InputErrors listing every problem found, each with FILE:LINE:COLUMN.
DEMIR_API RunConfig load_run_config(const std::string& path);
// Parses and validates a mission file on its own.
DEMIR_API Mission load_mission(const std::string& path);

// Parses YAML text safely: refuses empty documents, non-YAML, and alias expansion that would
// blow up ("billion laughs"). Used for every file demir reads.
DEMIR_API YAML::Node load_yaml_file(const std::string& path);
DEMIR_API YAML::Node load_yaml_string(const std::string& text, const std::string& name);

// The same from an already loaded top-level block (tests, inline text). A run config's
// relative `mission:` path is resolved against the directory of `root.file()`.
DEMIR_API Mission parse_mission(const Params& root);
DEMIR_API RunConfig parse_run_config(const Params& root);

// A run config names a team or a mission file; anything else is read as a mission.
enum class InputKind { mission, run_config };
DEMIR_API InputKind detect_input_kind(const YAML::Node& root);

// Every slot of every task can be filled: at least `count` robots have all the slot's
// capabilities (and capacity >= reqcs), and enough distinct robots exist for all slots together
// (a robot fills at most one slot of a task). Throws InputErrors naming the capabilities and
// how many robots have them. `extra_caps` adds, per task type, capabilities every member needs.
DEMIR_API void validate_staffing(const Mission& mission, const Team& team,
                                 const std::map<std::string, std::vector<std::string>>& extra_caps = {});

// Plugin-dependent validation. Checks that every named plugin exists for its kind (reported at
// the YAML location that named it, with the loader's explanation), creates the task types,
// cost functions, tie-break rule and world model with their parameter blocks (so their own
// `allow()` checks run; transports are only looked up: creating one may open sockets), calls
// each task type's validate() on its tasks, and re-checks staffing with the task types'
// required capabilities. Throws InputErrors listing every problem.
// With MissingPlugin::skip, absent plugins are not errors: they are returned, e.g.
// "world_model 'kinematic'", and whatever depends on them is not checked.
enum class MissingPlugin { error, skip };
DEMIR_API std::vector<std::string> validate_plugins(const RunConfig& config, PluginLoader& loader,
                                                    MissingPlugin missing = MissingPlugin::error);
DEMIR_API std::vector<std::string> validate_plugins(const Mission& mission, PluginLoader& loader,
                                                    MissingPlugin missing = MissingPlugin::error);

}  // namespace demir
