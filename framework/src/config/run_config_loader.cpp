// Reads a run config (docs/config.md, "Run config") and the mission it names, collecting every error.
#include "error_list.hpp"
#include "fields.hpp"

#include <demir/config/limits.hpp>
#include <demir/config/run_config.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace demir {

namespace {

namespace fs = std::filesystem;
using detail::ErrorList;

const std::vector<std::string> kTopKeys{"name",           "mission",    "team",  "world", "transport", "tie_break",
                                        "selection",      "selection_params", "cost_functions", "task_types",
                                        "agent",          "failures",    "distributed", "seed",       "time_step", "time_limit",
                                        "max_task_failures", "stall_timeout", "max_event_log_mb"};
const std::vector<std::string> kRobotKeys{"id", "capabilities", "capacity", "max_speed", "radius", "start"};
const std::vector<std::string> kGenerateKeys{"count", "prefix", "capabilities", "capacity", "max_speed", "radius"};
const std::vector<std::string> kSelections{"dptss", "greedy", "random"};
const std::vector<std::string> kAgentKeys{"auction_deadline", "heartbeat_period", "failure_timeout", "switch_margin",
                                          "statuses", "defer_announce", "relay_hops"};

// A robot's numbers other than its id and start, shared by explicit robots and generators.
void read_body(const Params& r, RobotSpec& spec, ErrorList& errs) {
  errs.attempt([&] { spec.capabilities = detail::capability_set(r, "capabilities"); });
  errs.attempt([&] {
    if (r.has("capacity")) spec.capacity = r.number("capacity", 0.0, "capacity units");
  });
  errs.attempt([&] { spec.max_speed = detail::positive(r, "max_speed", spec.max_speed, "m/s"); });
  errs.attempt([&] { spec.radius = detail::positive(r, "radius", spec.radius, "m"); });
}

// Robots r1..rN (zero-padded to the width of N, so ids sort in numeric order).
void generate(const Params& g, Team& team, ErrorList& errs) {
  if (!g.is_map()) g.fail(std::string("'generate': expected a mapping {count, prefix, capabilities, ...}, found ") + detail::kind_of(g));
  errs.add(g.unknown_keys(kGenerateKeys));
  const long count = g.required_integer("count");
  const long max = static_cast<long>(limits::kMaxRobots);
  if (count < 1 || count > max)
    g.fail("count", "'count': expected 1 to " + std::to_string(max) + " robots, found " + std::to_string(count));
  if (team.robots.size() + static_cast<std::size_t>(count) > limits::kMaxRobots)
    g.fail("count", "'count': " + std::to_string(count) + " more robots make the team larger than the limit of " +
                        std::to_string(max) + " robots");
  const std::string prefix = g.string("prefix", "r");
  if (prefix.size() + std::to_string(count).size() > limits::kMaxNameBytes)
    g.fail("prefix", "'prefix': generated ids would be longer than the limit of " + std::to_string(limits::kMaxNameBytes) +
                         " bytes");
  RobotSpec body;
  body.where = g.location();
  read_body(g, body, errs);
  const std::size_t width = std::to_string(count).size();
  for (long i = 1; i <= count; ++i) {
    RobotSpec r = body;
    std::string n = std::to_string(i);
    r.id = prefix + std::string(width - n.size(), '0') + n;
    team.robots.push_back(std::move(r));
  }
}

void read_robot(const Params& r, Team& team, ErrorList& errs) {
  if (!r.is_map()) r.fail(std::string("robot: expected a mapping {id, capabilities, ...}, found ") + detail::kind_of(r));
  if (r.has("generate")) {
    errs.add(r.unknown_keys({"generate"}));
    generate(r.child("generate"), team, errs);
    return;
  }
  errs.add(r.unknown_keys(kRobotKeys));
  if (team.robots.size() >= limits::kMaxRobots)
    r.fail("a team of more than " + std::to_string(limits::kMaxRobots) + " robots is over the limit");
  RobotSpec spec;
  spec.where = r.location();
  spec.id = detail::id_of(r, "robot");
  read_body(r, spec, errs);
  errs.attempt([&] {
    if (r.has("start")) spec.start = detail::pose_of(r.child("start"));
  });
  team.robots.push_back(std::move(spec));
}

Team read_team(const Params& root, ErrorList& errs) {
  Team team;
  const Params t = root.child("team");
  if (!t.node().IsDefined() || t.node().IsNull()) {
    errs.add(InputError(t.node().IsDefined() ? t.location() : root.location(),
                        "missing required field 'team': expected a list of robots or {generate: {count, ...}}"));
    return team;
  }
  if (t.is_sequence() && t.size() == 0) {
    errs.add(InputError(t.location(), "'team': expected at least one robot"));
    return team;
  }
  if (t.is_map()) {
    errs.attempt([&] { read_robot(t, team, errs); });
  } else if (t.is_sequence()) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::size_t errors = errs.size();
      errs.attempt([&] { read_robot(t.at(i), team, errs); });
      // A full team refused an entry: one error for it, not one for every entry after.
      if (team.robots.size() >= limits::kMaxRobots && errs.size() > errors) break;
    }
  } else {
    errs.add(InputError(t.location(), std::string("'team': expected a list of robots or {generate: {...}}, found ") +
                                          detail::kind_of(t)));
  }
  std::map<std::string, SourceLocation> seen;
  for (const auto& r : team.robots) {
    const auto [it, fresh] = seen.emplace(r.id, r.where);
    if (!fresh) errs.add(InputError(r.where, "duplicate robot id '" + r.id + "' (first declared at " + it->second.str() + ")"));
  }
  return team;
}

// `world: kinematic` or `world: {id: kinematic, params: {...}}`.
PluginChoice read_choice(const Params& root, const std::string& key, const PluginChoice& fallback, ErrorList& errs) {
  const Params c = root.child(key);
  PluginChoice out = fallback;
  out.where = root.location();
  if (c.empty()) return out;
  if (c.node().IsScalar()) {
    out.id = c.as_string();
    out.where = c.location();
    out.params = Params(YAML::Node(YAML::NodeType::Undefined), root.file());
  } else if (c.is_map()) {
    errs.add(c.unknown_keys({"id", "params"}));
    out.id = c.required_string("id");
    out.where = c.location("id");
    out.params = c.child("params");
    if (!out.params.empty() && !out.params.is_map())
      out.params.fail("'" + key + ".params': expected a mapping, found " + std::string(detail::kind_of(out.params)));
  } else {
    c.fail("'" + key + "': expected a plugin id or {id, params}, found " + std::string(detail::kind_of(c)));
  }
  if (out.id.empty()) c.fail("'" + key + "': the plugin id must not be empty");
  return out;
}

Mission read_mission(const Params& root) {
  const Params m = root.child("mission");
  if (m.empty()) {
    throw InputError(root.location(), "missing required field 'mission': expected a mission file path or an inline mission");
  }
  if (m.is_map()) return parse_mission(m);  // inline: errors are in this file
  const std::string rel = m.as_string();
  const fs::path base = fs::path(root.file()).parent_path();
  const fs::path full = fs::path(rel).is_absolute() ? fs::path(rel) : (base / rel).lexically_normal();
  std::error_code ec;
  if (!fs::exists(full, ec))
    m.fail("mission file '" + rel + "' not found (looked for " + full.string() + ", relative to the config's folder)");
  YAML::Node node;
  try {
    node = load_yaml_file(full.string());
  } catch (const InputError& e) {
    // A file that cannot be read at all (a directory, a FIFO...) is the `mission:` line's fault.
    if (e.where().line > 0) throw;
    m.fail("mission file '" + rel + "': " + e.message());
  }
  // Read as a mission, a run config would give an "unknown key" for each of its keys.
  if (detect_input_kind(node) == InputKind::run_config) {
    if (fs::equivalent(full, fs::path(root.file()), ec))
      m.fail("'mission' names this run config itself; expected a mission file (with 'tasks') or an inline mission");
    m.fail("mission file '" + rel + "' is a run config (it has 'team' or 'mission'), not a mission; expected "
           "a mission file (with 'tasks') or an inline mission");
  }
  return parse_mission(Params(node, full.string()));
}

void read_agent(const Params& root, AgentConfig& agent, ErrorList& errs) {
  const Params a = root.child("agent");
  if (a.empty()) return;
  if (!a.is_map()) {
    errs.add(InputError(a.location(), std::string("'agent': expected a mapping, found ") + detail::kind_of(a)));
    return;
  }
  // Every key an agent reads is read here, so validate refuses what an agent would.
  errs.add(a.unknown_keys(kAgentKeys));
  errs.attempt([&] { agent.auction_deadline = a.number("auction_deadline", agent.auction_deadline, "s"); });
  if (a.has("auction_deadline")) agent.auction_deadline_where = a.location("auction_deadline");
  errs.attempt([&] { agent.heartbeat_period = detail::positive(a, "heartbeat_period", agent.heartbeat_period, "s"); });
  errs.attempt([&] { agent.failure_timeout = detail::positive(a, "failure_timeout", agent.failure_timeout, "s"); });
  errs.attempt([&] { agent.switch_margin = a.number("switch_margin", agent.switch_margin); });
  errs.attempt([&] {
    const std::string statuses = a.string("statuses", agent.periodic_statuses ? "periodic" : "delta");
    if (statuses != "delta" && statuses != "periodic")
      a.fail("statuses", "'statuses': expected 'delta' or 'periodic', found '" + statuses + "'");
    agent.periodic_statuses = statuses == "periodic";
  });
  errs.attempt([&] { agent.defer_announce = a.boolean("defer_announce", agent.defer_announce); });
  errs.attempt([&] {
    if (!a.has("relay_hops")) return;
    const long hops = a.integer("relay_hops", 0);
    if (hops < 0 || hops > 64) a.fail("relay_hops", "'relay_hops': expected a whole number from 0 to 64, found " + std::to_string(hops));
    agent.relay_hops = static_cast<int>(hops);
  });
  if (agent.failure_timeout <= agent.heartbeat_period)
    errs.add(InputError(a.has("failure_timeout") ? a.location("failure_timeout") : a.location(),
                        "'failure_timeout' must exceed 'heartbeat_period', or every robot would be presumed failed"));
}

// failures: [{robot: r2, at: 30}]: known robots only, times finite, >= 0 and within time_limit (s).
void read_failures(const Params& root, RunConfig& c, ErrorList& errs) {
  const Params f = root.child("failures");
  if (f.empty()) return;
  if (!f.is_sequence()) {
    errs.add(InputError(f.location(), std::string("'failures': expected a list of {robot, at}, found ") + detail::kind_of(f)));
    return;
  }
  std::vector<std::string> ids;
  for (const auto& r : c.team.robots) ids.push_back(r.id);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Params e = f.at(i);
    if (!e.is_map()) {
      errs.add(InputError(e.location(), std::string("failure: expected a mapping {robot, at}, found ") + detail::kind_of(e)));
      continue;
    }
    errs.add(e.unknown_keys({"robot", "at"}));
    FailureSpec spec;
    spec.where = e.location();
    const bool robot_ok = errs.attempt([&] {
      spec.robot = e.required_string("robot");
      // A team that failed to load has said so already; checking names against it would only add noise.
      if (!ids.empty() && std::find(ids.begin(), ids.end(), spec.robot) == ids.end()) {
        std::string msg = "failure: unknown robot '" + spec.robot + "'";
        const std::string near = nearest(spec.robot, ids);
        msg += near.empty() ? " (not in the team)" : "; did you mean '" + near + "'?";
        e.fail("robot", msg);
      }
    });
    const bool at_ok = errs.attempt([&] {
      spec.at = e.required_number("at", "s");
      // A failure after the end would silently never happen.
      if (spec.at > c.time_limit) {
        std::ostringstream ss;
        ss << "'at': " << spec.at << " s is past the time limit (" << c.time_limit << " s)";
        e.fail("at", ss.str());
      }
    });
    if (robot_ok && at_ok) c.failures.push_back(std::move(spec));
  }
}

std::uint64_t read_seed(const Params& root) {
  if (!root.has("seed")) return 1;
  const YAML::Node& n = root.node()["seed"];
  std::uint64_t seed = 0;
  // yaml-cpp would wrap "-1" into a huge unsigned, so the sign is checked on the text.
  if (!n.IsScalar() || n.Scalar().starts_with('-') || !YAML::convert<std::uint64_t>::decode(n, seed))
    root.fail("seed", "'seed': expected a non-negative integer, found " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a ") + (n.IsSequence() ? "list" : "mapping")));
  return seed;
}

void check_starts(const RunConfig& c, ErrorList& errs) {
  const Vec2& arena = c.mission.scenario.arena;
  for (const auto& r : c.team.robots) {
    if (!r.start) continue;
    const Vec2& p = r.start->position;
    if (p.x() < 0 || p.y() < 0 || p.x() > arena.x() || p.y() > arena.y()) {
      std::ostringstream ss;
      ss << "robot '" << r.id << "' starts at [" << p.x() << ", " << p.y() << "], outside the arena (from [0, 0] to ["
         << arena.x() << ", " << arena.y() << "] m)";
      errs.add(InputError(r.where, ss.str()));
    }
  }
}

// A block for a task type the mission never uses is almost always a misspelt type.
void check_type_keys(const Params& root, const RunConfig& c, ErrorList& errs) {
  std::vector<std::string> types;
  for (const auto& t : c.mission.tasks())
    if (std::find(types.begin(), types.end(), t.type) == types.end()) types.push_back(t.type);
  for (const char* block : {"cost_functions", "task_types"}) {
    const Params b = root.child(block);
    if (!b.is_map()) continue;
    for (const auto& kv : b.node()) {
      const std::string k = kv.first.Scalar();
      if (std::find(types.begin(), types.end(), k) != types.end()) continue;
      std::string msg = "'" + std::string(block) + "': no task of the mission has type '" + k + "'";
      const std::string near = nearest(k, types);
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      const YAML::Mark m = kv.first.Mark();
      errs.add(InputError(SourceLocation{root.file(), m.line + 1, m.column + 1}, msg));
    }
  }
}

}  // namespace

RunConfig parse_run_config(const Params& root) {
  // Read as a run config, a mission would give an "unknown key" for each of its keys.
  if (root.has("tasks") && detect_input_kind(root.node()) == InputKind::mission)
    throw InputError(SourceLocation{root.file(), 0, 0},
                     "this is a mission file, not a run config; expected a run config that names it under "
                     "'mission:' and has a 'team:' (docs/config.md)");
  ErrorList errs;
  RunConfig c;
  c.source_file = root.file();
  c.name = fs::path(root.file()).stem().string();
  errs.add(root.unknown_keys(kTopKeys));
  errs.attempt([&] { c.name = root.string("name", c.name); });
  const bool mission_ok = errs.attempt([&] { c.mission = read_mission(root); });
  c.team = read_team(root, errs);
  errs.attempt([&] { c.world = read_choice(root, "world", c.world, errs); });
  errs.attempt([&] { c.transport = read_choice(root, "transport", c.transport, errs); });
  errs.attempt([&] { c.tie_break = read_choice(root, "tie_break", c.tie_break, errs); });
  errs.attempt([&] {
    c.selection = root.string("selection", c.selection);
    if (std::find(kSelections.begin(), kSelections.end(), c.selection) == kSelections.end()) {
      std::string msg = "unknown selection '" + c.selection + "'";
      const std::string near = nearest(c.selection, kSelections);
      msg += near.empty() ? "; expected dptss, greedy or random" : "; did you mean '" + near + "'?";
      root.fail("selection", msg);
    }
  });
  errs.attempt([&] {
    c.selection_params = root.child("selection_params");
    if (!c.selection_params.empty() && !c.selection_params.is_map())
      c.selection_params.fail(std::string("'selection_params': expected a mapping, found ") + detail::kind_of(c.selection_params));
  });
  errs.attempt([&] {
    const Params cf = root.child("cost_functions");
    if (cf.empty()) return;
    if (!cf.is_map()) cf.fail(std::string("'cost_functions': expected a mapping {task type: cost function}, found ") + detail::kind_of(cf));
    for (const auto& type : cf.keys())
      errs.attempt([&] {
        if (cf.child(type).empty()) cf.fail(type, "'cost_functions." + type + "': expected a plugin id or {id, params}");
        c.cost_functions[type] = read_choice(cf, type, {}, errs);
      });
  });
  errs.attempt([&] {
    const Params tt = root.child("task_types");
    if (tt.empty()) return;
    if (!tt.is_map()) tt.fail(std::string("'task_types': expected a mapping {task type: parameters}, found ") + detail::kind_of(tt));
    for (const auto& type : tt.keys()) {
      const Params p = tt.child(type);
      if (!p.empty() && !p.is_map())
        errs.add(InputError(p.location(), "'task_types." + type + "': expected a mapping of parameters, found " + detail::kind_of(p)));
      else
        c.task_type_params[type] = p;
    }
  });
  read_agent(root, c.agent, errs);
  errs.attempt([&] {
    c.distributed = root.child("distributed");
    if (!c.distributed.empty() && !c.distributed.is_map())
      c.distributed.fail(std::string("'distributed': expected a mapping, found ") + detail::kind_of(c.distributed));
  });
  errs.attempt([&] { c.seed = read_seed(root); });
  errs.attempt([&] { c.time_step = detail::positive(root, "time_step", c.time_step, "s"); });
  errs.attempt([&] { c.time_limit = detail::positive(root, "time_limit", c.time_limit, "s"); });
  read_failures(root, c, errs);  // after time_limit, which bounds the failure times
  if (c.time_step > c.time_limit)
    errs.add(InputError(root.location("time_step"), "'time_step' must not exceed 'time_limit'"));
  else if (const auto why = limits::steps_over_limit(c.time_step, c.time_limit))
    errs.add(InputError(root.has("time_step") ? root.location("time_step") : root.location("time_limit"), *why));
  errs.attempt([&] {
    const long n = root.integer("max_task_failures", c.max_task_failures);
    if (n < 1 || n > 1000000)
      root.fail("max_task_failures", "'max_task_failures': expected 1 to 1000000 failures, found " + std::to_string(n));
    c.max_task_failures = static_cast<int>(n);
  });
  errs.attempt([&] { c.stall_timeout = detail::positive(root, "stall_timeout", c.stall_timeout, "s"); });
  errs.attempt([&] { c.max_event_log_mb = detail::positive(root, "max_event_log_mb", c.max_event_log_mb, "MB"); });
  // Cross-checks need both halves; a broken mission has already said what is wrong with it.
  if (mission_ok) check_type_keys(root, c, errs);
  if (mission_ok && !c.team.robots.empty()) {
    check_starts(c, errs);
    errs.attempt([&] { validate_staffing(c.mission, c.team); });
  }
  errs.throw_if_any();
  return c;
}

RunConfig load_run_config(const std::string& path) { return parse_run_config(Params(load_yaml_file(path), path)); }

}  // namespace demir
