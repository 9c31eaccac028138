#include <demir/sim/runner.hpp>

#include <demir/agent/agent.hpp>
#include <demir/core/id_index.hpp>
#include <demir/protocol/codec.hpp>
#include <demir/sim/agent_setup.hpp>

#include "decode_cache.hpp"
#include "event_log.hpp"
#include "failure_schedule.hpp"
#include "folder_recorder.hpp"
#include "message_rounds.hpp"
#include "stop_rule.hpp"
#include "summary.hpp"
#include "team_stats.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace demir::sim {

namespace {

using Json = nlohmann::ordered_json;

// Positions only change when the world steps or a robot fails, while the transport asks for
// them per receiver of every message: they are read once per step (refresh()).
class Environment final : public TransportEnvironment {
 public:
  Environment(const WorldModel& world, const std::vector<std::string>& ids) : world_(world) {
    for (const auto& id : ids) index_.add(id);
    positions_.resize(index_.size());
  }
  void refresh(const std::vector<char>& dead) {
    for (std::size_t i = 0; i < positions_.size(); ++i)
      positions_[i] = dead[i] ? std::nullopt : std::optional<Vec2>(world_.robot(index_.id(static_cast<int>(i))).pose.position);
    ++placement_;
  }
  [[nodiscard]] std::optional<Vec2> position(const std::string& robot) const override {
    const int i = index_.find(robot);
    if (i < 0) return std::nullopt;
    return positions_[static_cast<std::size_t>(i)];
  }
  [[nodiscard]] double now() const override { return world_.time(); }
  [[nodiscard]] std::uint64_t placement() const override { return placement_; }

 private:
  const WorldModel& world_;
  IdIndex index_;
  std::vector<std::optional<Vec2>> positions_;
  std::uint64_t placement_{0};
};

}  // namespace

std::string to_json_line(const agent::Event& e) {
  Json j;
  j["t"] = e.t;
  j["type"] = e.type;
  if (!e.task.empty()) j["task"] = e.task;
  if (!e.robots.empty() || e.type != "mission_end") j["robots"] = e.robots;
  if (e.cost) j["cost"] = std::isfinite(*e.cost) ? Json(*e.cost) : Json(nullptr);
  if (e.reqno) j["reqno"] = *e.reqno;
  if (e.previous) j["previous"] = *e.previous;
  if (!e.auctioneer.empty()) j["auctioneer"] = e.auctioneer;
  if (!e.for_task.empty()) j["for"] = e.for_task;
  if (!e.by.empty()) j["by"] = e.by;
  if (e.achieved) j["achieved"] = *e.achieved;
  if (!e.reason.empty() || e.type == "mission_end") j["reason"] = e.reason;
  return j.dump();
}

RunResult run(const RunConfig& config, const RunOptions& options, PluginLoader& loader) {
  const Mission& mission = config.mission;
  const Team& team = config.team;
  std::vector<InputError> errors;

  // Plugins: one instance of each task type and cost function, shared by every agent.
  auto plugins = load_task_plugins(config, loader);
  const auto& types = plugins.types;
  for (const auto& t : mission.tasks()) {
    try {
      types.at(t.type)->validate(t, mission.scenario);
    } catch (const InputError& e) {
      errors.push_back(e);
    }
  }
  for (const auto& f : options.failures)
    if (!team.find(f.robot)) errors.emplace_back("failure injection: no robot '" + f.robot + "' in the team");
  if (!errors.empty()) throw InputErrors(std::move(errors));

  auto world = loader.create<WorldModel>(config.world.id, config.world.params);
  auto transport = options.transport ? options.transport
                                     : loader.create<Transport>(config.transport.id, config.transport.params);
  load_tie_break(config, loader, plugins);
  const bool spatial = world->features().spatial;
  world->setup(mission.scenario, team, config.seed);

  std::vector<std::string> ids;
  std::vector<std::unique_ptr<AgentEndpoint>> agents;
  std::vector<Vec2> start;
  for (const auto& r : team.robots) {
    ids.push_back(r.id);
    start.push_back(world->robot(r.id).pose.position);
    auto setup = make_agent_setup(config, plugins, r, world->robot(r.id).pose, spatial, transport->max_delivery_delay(),
                                  transport->range());
    agents.push_back(options.agents ? options.agents(std::move(setup))
                                    : std::make_unique<LocalAgent>(std::move(setup)));
  }
  std::vector<char> is_dead(ids.size(), 0);  // by agent index: the loops below ask every round
  Environment env(*world, ids);
  env.refresh(is_dead);
  transport->open(ids, ids, env, config.seed);

  RunResult result;
  result.tasks_total = mission.size();
  result.delivery_delay = transport->max_delivery_delay();
  std::vector<double> decision_us;
  TeamStats stats(start);
  const IdIndex& agent_index = *plugins.team_index;  // the team's ids, in team order as `ids`
  FailureSchedule failures(options.failures);
  StopRule stop_rule(config, types, failures);
  EventLog event_log(config.max_event_log_mb);

  auto recorders = options.recorders;
  if (!options.out_dir.empty()) recorders.insert(recorders.begin(), std::make_shared<FolderRecorder>(options.out_dir, options.overwrite));
  auto log = [&](const agent::Event& e) {
    if (!stop_rule.admit(e)) return;
    const auto line = event_log.keep(e);
    if (!line) return;
    if (e.type == "task_achieved") {
      for (const auto& r : e.robots)
        if (const int i = agent_index.find(r); i >= 0) stats.achieved(static_cast<std::size_t>(i));
      result.completion_time = e.t;
    }
    stop_rule.kept(e);
    for (const auto& r : recorders) r->event(e, *line);
    result.events.push_back(e);
  };
  auto flush = [&](std::size_t i, agent::Outbox& out) {
    for (auto& e : out.events) log(e);
    for (auto& m : out.messages) transport->send(Envelope{ids[i], m.to, protocol::encode(m.message)});
    decision_us.insert(decision_us.end(), out.decision_us.begin(), out.decision_us.end());
    const bool sent = !out.messages.empty();
    out = {};
    return sent;
  };

  const double dt = config.time_step;
  auto last_progress = std::chrono::steady_clock::now();
  long step_index = 0;
  DecodeCache decoded(plugins.team_index.get(), mission);
  MessageRounds rounds(agents, ids, *transport, *world, decoded, options.max_rounds);
  const long traj_every = options.trajectory_period > 0 ? std::max(1L, std::lround(options.trajectory_period / dt)) : 1;

  // Anything that escapes the loop (a plugin's PluginFailure or bad input, a full disk) ends the
  // run here: what it recorded stays written, the summary says it is incomplete and why, and
  // the error goes on to the caller.
  std::exception_ptr stopped_by;
  try {
    while (true) {
      const double now = world->time();
      result.end_time = now;  // so far
      for (const auto& robot : failures.due(now)) {
        is_dead[static_cast<std::size_t>(std::find(ids.begin(), ids.end(), robot) - ids.begin())] = 1;
        world->disable(robot);
        log({.t = now, .type = "robot_failed", .robots = {robot}});
      }
      env.refresh(is_dead);
      const auto commands = rounds.run(now, dt, is_dead, flush, result.refused);
      for (std::size_t i = 0; i < agents.size(); ++i)
        if (!is_dead[i]) world->command(ids[i], commands[i]);

      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto st = world->robot(ids[i]);
        stats.moved(i, st.pose.position);
        if (step_index % traj_every == 0)
          for (const auto& r : recorders) r->pose(now, ids[i], st.pose);
      }

      const std::string stop = stop_rule.check(now, event_log.dropped() > 0);
      result.achieved = stop_rule.achieved();
      if (options.progress &&
          (!stop.empty() || std::chrono::steady_clock::now() - last_progress > std::chrono::milliseconds(250))) {
        last_progress = std::chrono::steady_clock::now();
        options.progress({now, stop_rule.achieved_count(), mission.size(), transport->stats().sent, !stop.empty()});
      }
      if (!stop.empty()) {
        result.reason = stop;
        result.end_time = now;
        log({.t = now, .type = "mission_end", .reason = stop, .achieved = result.achieved});
        break;
      }
      for (std::size_t i = 0; i < agents.size(); ++i)
        if (!is_dead[i]) stats.spent(i, agents[i]->busy(), dt);
      world->step(dt);
      ++step_index;
    }
    result.transport = transport->stats();
    transport->close();
  } catch (const std::exception& e) {
    stopped_by = std::current_exception();
    result.achieved = false;
    result.reason = std::string("incomplete: ") + e.what();
    try {
      result.transport = transport->stats();  // what it counted so far, unless it is what failed
    } catch (const std::exception&) {
    }
    log({.t = result.end_time, .type = "mission_end", .reason = result.reason, .achieved = false});
  }
  if (!result.achieved) result.completion_time = result.end_time;
  result.tasks_achieved = stop_rule.achieved_count();
  result.events_dropped = event_log.dropped();

  std::vector<std::string> lost;
  for (const auto& a : agents) lost.push_back(a->lost());
  const auto summary = summary_json({result, static_cast<bool>(stopped_by), ids, stats, failures, lost, config.seed,
                                     options.deterministic_summary ? nullptr : &decision_us});
  for (const auto& r : recorders) r->finish(summary);
  if (stopped_by) std::rethrow_exception(stopped_by);
  return result;
}

}  // namespace demir::sim
