#include <demir/psplib/conversion.hpp>

#include <demir/config/limits.hpp>
#include <demir/core/error.hpp>

#include <charconv>
#include <set>
#include <sstream>

namespace demir::psplib {

namespace {

// The dummy source and sink: no work, no resources. Other empty jobs are kept as tasks.
bool dropped(const Instance& inst, const Job& j) {
  const bool empty = j.duration == 0 && std::all_of(j.requests.begin(), j.requests.end(), [](int r) { return r == 0; });
  return empty && (j.number == 1 || j.number == static_cast<int>(inst.jobs.size()));
}

std::string task_id(int job) { return "j" + std::to_string(job); }
std::string capability(std::size_t resource) { return "R" + std::to_string(resource + 1); }
std::string robot_id(std::size_t resource, int unit) {
  return "r" + std::to_string(resource + 1) + "_" + std::to_string(unit);
}

// Predecessors of every job among the kept ones: an arc through a dropped job is rewired to
// that job's own kept predecessors.
std::vector<std::set<int>> kept_predecessors(const Instance& inst) {
  const std::size_t n = inst.jobs.size();
  std::vector<std::set<int>> direct(n), kept(n);
  for (const auto& j : inst.jobs)
    for (const int s : j.successors) direct[static_cast<std::size_t>(s - 1)].insert(j.number);
  // Jobs are not guaranteed to be numbered topologically, so resolve by memoised search.
  std::vector<char> done(n, 0);
  auto resolve = [&](auto&& self, std::size_t i) -> const std::set<int>& {
    if (done[i]) return kept[i];
    done[i] = 1;  // the instance is acyclic (checked by the parser), so this terminates
    for (const int p : direct[i]) {
      const auto& pj = inst.jobs[static_cast<std::size_t>(p - 1)];
      if (!dropped(inst, pj)) {
        kept[i].insert(p);
      } else {
        const auto& through = self(self, static_cast<std::size_t>(p - 1));
        kept[i].insert(through.begin(), through.end());
      }
    }
    return kept[i];
  };
  for (std::size_t i = 0; i < n; ++i) resolve(resolve, i);
  return kept;
}

// The shortest text that reads back as the same double (0.1, not 0.10000000000000001).
std::string number(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

std::vector<Slot> slots_of(const Job& j) {
  std::vector<Slot> slots;
  for (std::size_t r = 0; r < j.requests.size(); ++r)
    if (j.requests[r] > 0) {
      Slot s;
      s.capabilities = {capability(r)};
      s.count = j.requests[r];
      slots.push_back(std::move(s));
    }
  // A job that uses no resource still needs someone to do it: any one robot.
  if (slots.empty()) slots.push_back(Slot{});
  return slots;
}

}  // namespace

Converted convert(const Instance& inst) {
  Converted out;
  out.mission.name = inst.name;
  out.mission.description = "PSPLIB " + inst.name + " (converted)";
  out.mission.source_file = inst.file;
  const auto preds = kept_predecessors(inst);
  for (const auto& j : inst.jobs) {
    if (dropped(inst, j)) continue;
    Task t;
    t.id = task_id(j.number);
    t.type = "work";
    t.slots = slots_of(j);
    for (const int p : preds[static_cast<std::size_t>(j.number - 1)]) t.deps.push_back(task_id(p));
    YAML::Node relinfo;
    relinfo["duration"] = j.duration;
    t.relinfo = Params(relinfo, inst.file);
    t.where = SourceLocation{inst.file, j.line, 1};
    out.mission.add(std::move(t));
  }
  out.mission.index();
  // One robot per unit of capacity: a team over the limit is refused here, where the
  // capacities are written, rather than in the config the import would write.
  std::size_t units = 0;
  for (const int c : inst.capacities) units += static_cast<std::size_t>(std::max(c, 0));
  if (units > limits::kMaxRobots)
    throw InputError(SourceLocation{inst.file, inst.capacities_line, 1},
                     "the capacities sum to " + std::to_string(units) + " units, one robot each: over the limit of " +
                         std::to_string(limits::kMaxRobots) + " robots in a team");
  for (std::size_t r = 0; r < inst.capacities.size(); ++r)
    for (int u = 1; u <= inst.capacities[r]; ++u) {
      RobotSpec robot;
      robot.id = robot_id(r, u);
      robot.capabilities = {capability(r)};
      out.team.robots.push_back(std::move(robot));
    }
  return out;
}

RunConfig run_config(const Instance& inst, const ConversionOptions& options) {
  if (options.traffic != "legacy" && options.traffic != "lean")
    throw InputError("traffic: expected 'lean' or 'legacy', found '" + options.traffic + "'");
  Converted c = convert(inst);
  RunConfig config;
  config.source_file = inst.file;
  config.name = inst.name;
  config.mission = std::move(c.mission);
  config.team = std::move(c.team);
  config.world.id = "abstract";
  config.transport.id = "ideal";
  config.tie_break.id = "gpr";
  config.selection = options.selection;
  // The traffic rules (docs/psplib.md): lean = delta statuses and deferred announces.
  config.agent.periodic_statuses = options.traffic == "legacy";
  config.agent.defer_announce = options.traffic == "lean";
  config.seed = options.seed;
  config.time_step = options.time_step;
  config.time_limit = options.time_limit > 0 ? options.time_limit : 10.0 * std::max(inst.horizon, 1);
  if (!(config.time_step > 0) || config.time_step > config.time_limit)
    throw InputError("time step " + number(config.time_step) + " s: expected more than 0 and at most the time limit (" +
                     number(config.time_limit) + " s)");
  if (const auto why = limits::steps_over_limit(config.time_step, config.time_limit)) throw InputError(*why);
  validate_staffing(config.mission, config.team);  // as reading the config back checks it
  return config;
}

std::string run_config_yaml(const Instance& inst, const ConversionOptions& options) {
  const RunConfig c = run_config(inst, options);
  int robots = 0;
  std::ostringstream caps;
  for (std::size_t r = 0; r < inst.capacities.size(); ++r) {
    robots += inst.capacities[r];
    caps << (r ? " " : "") << inst.capacities[r];
  }
  std::ostringstream y;
  y << "# demir run config converted from PSPLIB " << inst.name << " (see docs/psplib.md).\n"
    << "# " << c.mission.size() << " jobs; capacities " << caps.str() << " -> " << robots
    << " robots; horizon " << inst.horizon << ". One period is one simulated second.\n"
    << "name: " << c.name << "\n"
    << "seed: " << c.seed << "\n"
    << "time_step: " << number(c.time_step) << "\n"
    << "time_limit: " << number(c.time_limit) << "\n"
    << "selection: " << c.selection << "\n"
    << "world: {id: " << c.world.id << "}\n"
    << "transport: {id: " << c.transport.id << "}\n"
    << "tie_break: {id: " << c.tie_break.id << "}\n"
    << "agent: {statuses: " << (c.agent.periodic_statuses ? "periodic" : "delta") << ", defer_announce: "
    << (c.agent.defer_announce ? "true" : "false") << "}\n";
  y << "team:\n";
  for (const auto& r : c.team.robots) y << "  - {id: " << r.id << ", capabilities: [" << r.capabilities[0] << "]}\n";
  y << "mission:\n"
    << "  mission: {name: " << c.mission.name << ", description: \"" << c.mission.description << "\"}\n"
    << "  tasks:\n";
  for (const auto& t : c.mission.tasks()) {
    y << "    - {id: " << t.id << ", type: work, slots: [";
    for (std::size_t s = 0; s < t.slots.size(); ++s) {
      y << (s ? ", " : "") << "{capabilities: [";
      for (std::size_t k = 0; k < t.slots[s].capabilities.size(); ++k) y << (k ? ", " : "") << t.slots[s].capabilities[k];
      y << "], count: " << t.slots[s].count << "}";
    }
    y << "]";
    if (!t.deps.empty()) {
      y << ", deps: [";
      for (std::size_t d = 0; d < t.deps.size(); ++d) y << (d ? ", " : "") << t.deps[d];
      y << "]";
    }
    y << ", relinfo: {duration: " << number(t.relinfo.number("duration", 0.0)) << "}}\n";
  }
  return y.str();
}

}  // namespace demir::psplib
