#include <demir/sim/runner.hpp>

#include <demir/agent/agent.hpp>
#include <demir/core/id_index.hpp>
#include <demir/sim/agent_setup.hpp>
#include <demir/sim/output_folder.hpp>
#include <demir/protocol/codec.hpp>
#include <demir/staffing/reqno_rule.hpp>
#include <demir/staffing/slot_rows.hpp>

#include "decode_cache.hpp"
#include "livelock_watch.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <unistd.h>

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

struct RobotStats {
  double busy{0}, idle{0}, path{0};
  int tasks{0};
  Vec2 last{Vec2::Zero()};
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) ;
  return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
}

// Can the robots still alive ever do this task (its slots, with the reqno it now has)?
bool staffable(const Task& t, int reqno, const TaskType& type, const Team& team, const std::set<std::string>& dead) {
  auto req = type.required_capabilities();
  std::sort(req.begin(), req.end());
  const auto slots = staffing::slots_for_reqno(t.slots, reqno);
  std::vector<int> counts;
  for (const auto& s : slots) counts.push_back(s.count);
  std::vector<staffing::SlotRow> alive;
  for (const auto& r : team.robots)
    if (!dead.count(r.id)) alive.push_back(staffing::slot_row(r, slots, req, t.reqcs));
  return staffing::can_fill(counts, alive);
}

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
  for (const auto& r : team.robots) {
    ids.push_back(r.id);
    auto setup = make_agent_setup(config, plugins, r, world->robot(r.id).pose, spatial, transport->max_delivery_delay(),
                                  transport->range());
    agents.push_back(options.agents ? options.agents(std::move(setup))
                                    : std::make_unique<LocalAgent>(std::move(setup)));
  }
  std::set<std::string> dead;
  std::vector<char> is_dead(ids.size(), 0);  // by agent index: the loops below ask every round
  Environment env(*world, ids);
  env.refresh(is_dead);
  transport->open(ids, ids, env, config.seed);

  RunResult result;
  result.tasks_total = mission.size();
  result.delivery_delay = transport->max_delivery_delay();
  std::vector<double> decision_us;
  std::set<std::string> achieved;
  std::map<std::string, int> reqno;
  for (const auto& t : mission.tasks()) reqno[t.id] = t.reqno();
  std::vector<RobotStats> stats(ids.size());  // by agent index
  for (std::size_t i = 0; i < ids.size(); ++i) stats[i].last = world->robot(ids[i]).pose.position;
  const IdIndex& agent_index = *plugins.team_index;  // the team's ids, in team order as `ids`

  std::ofstream events_out, traj_out;
  if (!options.out_dir.empty()) {
    claim_output_folder(options.out_dir, options.overwrite);
    events_out.open(options.out_dir / "events.jsonl");
    traj_out.open(options.out_dir / "trajectories.csv");
    if (!events_out || !traj_out) throw InputError("cannot write to output folder '" + options.out_dir.string() + "'");
    traj_out << "t,robot,x,y,heading\n";
  }
  bool restaff = true;  // staffability changes only when a robot fails or a reqno grows
  LivelockWatch livelock(config.max_task_failures, config.stall_timeout);
  // The event log's bound (max_event_log_mb): past it nothing more is kept, written or held in
  // memory, and the run stops at the end of the tick; mission_end is always written.
  const double log_limit = config.max_event_log_mb * 1e6;
  double log_bytes = 0;
  std::uint64_t events_dropped = 0;
  auto log = [&](const agent::Event& e) {
    if (e.type == "task_achieved" && !achieved.insert(e.task).second) return;  // final: once
    livelock.on_event(e);
    const std::string line = to_json_line(e);
    if (e.type != "mission_end" && (events_dropped > 0 || log_bytes + static_cast<double>(line.size()) + 1 > log_limit)) {
      ++events_dropped;
      return;
    }
    log_bytes += static_cast<double>(line.size()) + 1;
    if (e.type == "task_achieved") {
      for (const auto& r : e.robots)
        if (const int i = agent_index.find(r); i >= 0) ++stats[static_cast<std::size_t>(i)].tasks;
      result.completion_time = e.t;
    }
    if (e.type == "reqno_changed" && e.reqno) reqno[e.task] = std::max(reqno[e.task], *e.reqno), restaff = true;
    if (e.type == "robot_failed") restaff = true;
    if (events_out.is_open()) events_out << line << '\n';
    result.events.push_back(e);
  };
  auto flush = [&](const std::string& from, agent::Outbox& out) {
    for (auto& e : out.events) log(e);
    for (auto& m : out.messages) transport->send(Envelope{from, m.to, protocol::encode(m.message)});
    decision_us.insert(decision_us.end(), out.decision_us.begin(), out.decision_us.end());
    const bool sent = !out.messages.empty();
    out = {};
    return sent;
  };

  const double dt = config.time_step;
  const bool tty = options.progress && isatty(STDERR_FILENO);
  auto last_progress = std::chrono::steady_clock::now();
  std::size_t failure_next = 0;
  auto failures = options.failures;
  std::stable_sort(failures.begin(), failures.end(), [](const Failure& a, const Failure& b) { return a.at < b.at; });
  long step_index = 0;
  DecodeCache decoded(plugins.team_index.get(), mission);
  agent::Inbox inbox;
  std::vector<const Envelope*> envelopes;  // a round's, as the transport holds them
  std::vector<std::shared_ptr<const Envelope>> held;
  const long traj_every = options.trajectory_period > 0 ? std::max(1L, std::lround(options.trajectory_period / dt)) : 1;

  // Anything that escapes the loop (a plugin's PluginFailure or bad input, a full disk) ends the
  // run here: what it recorded stays written, the summary says it is incomplete and why, and
  // the error goes on to the caller.
  std::exception_ptr stopped_by;
  std::string stopped_why;
  try {
    while (true) {
      const double now = world->time();
      result.end_time = now;  // so far
      while (failure_next < failures.size() && failures[failure_next].at <= now + 1e-9) {
        const auto& f = failures[failure_next++];
        if (!dead.insert(f.robot).second) continue;
        is_dead[static_cast<std::size_t>(std::find(ids.begin(), ids.end(), f.robot) - ids.begin())] = 1;
        world->disable(f.robot);
        log({.t = now, .type = "robot_failed", .robots = {f.robot}});
      }
      env.refresh(is_dead);
      agent::Outbox out;
      decoded.clear();
      std::vector<RobotCommand> commands(agents.size());
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (is_dead[i]) continue;
        commands[i] = agents[i]->step(now, dt, world->robot(ids[i]), out);
        flush(ids[i], out);
      }
      // Message rounds until quiet, then let deadline-0 auctions close and agents decide on the
      // news, until nothing more is said. A robot that committed during the rounds steps again at
      // this instant (its first command replaces the idle one), so a coalition formed now can
      // report in place and start now; then the rounds go on.
      for (int round = 0, restep = 0; round < options.max_rounds; ++round) {
        bool delivered = false;
        for (std::size_t i = 0; i < agents.size(); ++i) {
          transport->receive_view(ids[i], envelopes, held);
          if (is_dead[i] || envelopes.empty()) continue;
          inbox.clear();
          for (const auto* e : envelopes) {
            if (const auto d = decoded.decode(e->payload); d.message) inbox.push_back(d);
            else ++result.refused;
          }
          delivered = true;
          agents[i]->receive(now, inbox, out);
          flush(ids[i], out);
        }
        if (delivered) continue;
        bool said = false;
        for (std::size_t i = 0; i < agents.size(); ++i) {
          if (is_dead[i]) continue;
          agents[i]->quiet(now, out);
          said = flush(ids[i], out) || said;
        }
        if (said) continue;
        bool stepped = false;
        for (std::size_t i = 0; i < agents.size() && restep < options.max_rounds; ++i) {
          if (is_dead[i] || !agents[i]->wants_step()) continue;
          commands[i] = agents[i]->step(now, dt, world->robot(ids[i]), out);
          flush(ids[i], out);
          stepped = true;
        }
        if (!stepped) break;
        ++restep;
      }
      for (std::size_t i = 0; i < agents.size(); ++i)
        if (!is_dead[i]) world->command(ids[i], commands[i]);

      for (std::size_t i = 0; i < agents.size(); ++i) {
        const auto st = world->robot(ids[i]);
        auto& s = stats[i];
        s.path += distance(s.last, st.pose.position);
        s.last = st.pose.position;
        if (traj_out.is_open() && step_index % traj_every == 0) {
          char row[160];
          std::snprintf(row, sizeof row, "%.6f,%s,%.6f,%.6f,%.6f\n", now, ids[i].c_str(), st.pose.position.x(),
                        st.pose.position.y(), st.pose.heading);
          traj_out << row;
        }
      }

      std::string stop;
      if (achieved.size() == mission.size()) {
        result.achieved = true;
        stop = "achieved";
      } else if (restaff) {
        restaff = false;
        for (const auto& t : mission.tasks())
          if (!achieved.count(t.id) && !staffable(t, reqno[t.id], *types.at(t.type), team, dead)) {
            stop = "unachievable: no robots left for " + t.id;
            break;
          }
      }
      if (stop.empty() && !result.achieved)
        if (auto why = livelock.stop(now)) stop = std::move(*why);
      if (stop.empty() && events_dropped > 0) {
        char limit[32];
        std::snprintf(limit, sizeof limit, "%g", config.max_event_log_mb);
        stop = std::string("event log limit: events.jsonl reached max_event_log_mb = ") + limit + " MB";
      }
      if (stop.empty() && !result.achieved && now + dt > config.time_limit + 1e-9) stop = "time limit";
      if (tty && (!stop.empty() || std::chrono::steady_clock::now() - last_progress > std::chrono::milliseconds(250))) {
        last_progress = std::chrono::steady_clock::now();
        std::fprintf(stderr, "\r  t = %9.2f s   tasks %zu/%zu   messages %llu ", now, achieved.size(), mission.size(),
                     static_cast<unsigned long long>(transport->stats().sent));
        if (!stop.empty()) std::fprintf(stderr, "\n");
      }
      if (!stop.empty()) {
        result.reason = stop;
        result.end_time = now;
        log({.t = now, .type = "mission_end", .reason = stop, .achieved = result.achieved});
        break;
      }
      for (std::size_t i = 0; i < agents.size(); ++i) {
        if (is_dead[i]) continue;
        (agents[i]->busy() ? stats[i].busy : stats[i].idle) += dt;
      }
      world->step(dt);
      ++step_index;
    }
    result.transport = transport->stats();
    transport->close();
  } catch (const std::exception& e) {
    stopped_by = std::current_exception();
    stopped_why = e.what();
    result.achieved = false;
    result.reason = "incomplete: " + stopped_why;
    try {
      result.transport = transport->stats();  // what it counted so far, unless it is what failed
    } catch (const std::exception&) {
    }
    log({.t = result.end_time, .type = "mission_end", .reason = result.reason, .achieved = false});
  }
  if (!result.achieved) result.completion_time = result.end_time;
  result.tasks_achieved = achieved.size();
  result.events_dropped = events_dropped;

  if (!options.out_dir.empty()) {
    Json s;
    s["achieved"] = result.achieved;
    s["reason"] = result.reason;
    if (stopped_by) s["incomplete"] = true;
    s["tasks_total"] = result.tasks_total;
    s["tasks_achieved"] = result.tasks_achieved;
    s["completion_time_s"] = result.completion_time;
    double total_path = 0;
    // Summed in id order, as always: the same run gives the same bits whatever the team's order.
    std::vector<std::size_t> by_id(ids.size());
    for (std::size_t i = 0; i < by_id.size(); ++i) by_id[i] = i;
    std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    for (const std::size_t i : by_id) total_path += stats[i].path;
    s["total_path_length_m"] = total_path;
    s["messages_sent"] = result.transport.sent;
    s["bytes_sent"] = result.transport.bytes_sent;
    s["messages_delivered"] = result.transport.delivered;
    s["messages_dropped"] = result.transport.dropped;
    s["messages_refused"] = result.refused;
    s["events_dropped"] = events_dropped;
    s["seed"] = config.seed;
    Json robots = Json::object();
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const auto& id = ids[i];
      const auto& st = stats[i];
      robots[id] = {{"busy_s", st.busy}, {"idle_s", st.idle}, {"path_length_m", st.path}, {"tasks", st.tasks},
                    {"failed", dead.count(id) > 0}};
      if (const auto lost = agents[i]->lost(); !lost.empty()) robots[id]["agent_lost"] = lost;
    }
    s["robots"] = robots;
    if (!options.deterministic_summary) {
      double sum = 0, mx = 0;
      for (double d : decision_us) sum += d, mx = std::max(mx, d);
      s["decision_time_us"] = {{"count", decision_us.size()},
                               {"mean", decision_us.empty() ? 0.0 : sum / static_cast<double>(decision_us.size())},
                               {"p50", percentile(decision_us, 0.5)},
                               {"p99", percentile(decision_us, 0.99)},
                               {"max", mx}};
    }
    std::ofstream f(options.out_dir / "summary.json");
    f << s.dump(2) << '\n';
  }
  if (stopped_by) std::rethrow_exception(stopped_by);
  return result;
}

}  // namespace demir::sim
