#include <demir/sim/agent_setup.hpp>

#include <demir/selection/selection_policy.hpp>

namespace demir::sim {

AgentPlugins load_task_plugins(const RunConfig& config, PluginLoader& loader) {
  AgentPlugins p;
  for (const auto& t : config.mission.tasks()) {
    if (p.types.count(t.type)) continue;
    const auto tp = config.task_type_params.find(t.type);
    p.types[t.type] = loader.create<TaskType>(t.type, tp == config.task_type_params.end() ? Params() : tp->second);
    const auto c = config.cost_functions.find(t.type);
    p.costs[t.type] = c != config.cost_functions.end()
                          ? loader.create<CostFunction>(c->second.id, c->second.params)
                          : loader.create<CostFunction>(p.types[t.type]->default_cost_function(), Params());
  }
  auto index = std::make_shared<IdIndex>();
  for (const auto& r : config.team.robots) index->add(r.id);
  p.team_index = std::move(index);
  return p;
}

void load_tie_break(const RunConfig& config, PluginLoader& loader, AgentPlugins& plugins) {
  plugins.tie_break = loader.create<TieBreakRule>(config.tie_break.id, config.tie_break.params);
}

agent::AgentSetup make_agent_setup(const RunConfig& config, const AgentPlugins& plugins, const RobotSpec& robot,
                                   const Pose2& start, bool spatial, double delivery_delay,
                                   double radio_range) {
  agent::AgentSetup s;
  s.spec = robot;
  s.spec.start = start;
  s.mission = &config.mission;
  s.team = &config.team;
  s.task_types = plugins.types;
  s.cost_functions = plugins.costs;
  s.tie_break = plugins.tie_break;
  s.team_index = plugins.team_index;
  s.policy = selection::make_selection_policy(config.selection, config.selection_params);
  s.config = config.agent;
  s.spatial = spatial;
  s.delivery_delay = delivery_delay;
  s.radio_range = radio_range;
  s.seed = config.seed;
  return s;
}

}  // namespace demir::sim
