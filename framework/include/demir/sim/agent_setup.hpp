#pragma once
// Builds an agent's setup from a run config, the same way in every process that hosts agents:
// the runner (demir run, demir world) and an agent process (demir agent). One function, so
// that an agent in its own process is the same agent as in demir run.
#include <demir/agent/agent.hpp>
#include <demir/config/run_config.hpp>
#include <demir/plugin/loader.hpp>

#include <map>
#include <memory>
#include <string>

namespace demir::sim {

// What the agents of one process share: one instance of each task type and cost function
// (stateless; each member's TaskExecution holds its own state), the tie-break rule, and the
// team's id index (AgentSetup::team_index).
struct AgentPlugins {
  std::map<std::string, std::shared_ptr<TaskType>> types;          // by task type id
  std::map<std::string, std::shared_ptr<CostFunction>> costs;      // by task type id
  std::shared_ptr<TieBreakRule> tie_break;
  std::shared_ptr<const IdIndex> team_index;
};

// Task types and cost functions of the mission's tasks (no tie-break rule yet).
DEMIR_API AgentPlugins load_task_plugins(const RunConfig& config, PluginLoader& loader);
// The tie-break rule of the config into `plugins`.
DEMIR_API void load_tie_break(const RunConfig& config, PluginLoader& loader, AgentPlugins& plugins);

// The setup of `robot`'s agent, standing at `start` (where the world placed it), in a world
// whose Features::spatial is `spatial`, talking over a transport whose max_delivery_delay() is
// `delivery_delay` s and whose range() is `radio_range` m.
DEMIR_API agent::AgentSetup make_agent_setup(const RunConfig& config, const AgentPlugins& plugins, const RobotSpec& robot,
                                             const Pose2& start, bool spatial, double delivery_delay,
                                             double radio_range);

}  // namespace demir::sim
