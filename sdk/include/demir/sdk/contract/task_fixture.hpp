#pragma once
// A task-type contract fixture: what a generic suite cannot know about a task type — a small
// scenario, one task the type must accept, tasks it must refuse (with the error text expected),
// and the world to run the accepted one on. Written by the plugin's author, in YAML:
//
//   arena: {size: [3, 3]}            # arena / objects / zones exactly as in a mission file
//   zones: [{id: dock, center: [2.5, 2.5], size: [0.4, 0.4]}]
//   valid: {id: t, type: patrol, reqno: 1, relinfo: {route: [dock]}}
//   invalid:
//     - {error: "unknown zone", task: {id: bad, type: patrol, relinfo: {route: [nowhere]}}}
//   world: kinematic                 # or {id: ..., params: {...}}; default kinematic
//   params: {}                       # the task type's own parameter block
//   time_limit: 300                  # s, simulated; the valid task must be achieved by then
//   time_step: 0.05                  # s
//   seed: 1
#include <demir/config/params.hpp>
#include <demir/config/run_config.hpp>
#include <demir/core/error.hpp>
#include <demir/mission/mission.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace demir::contract {

struct InvalidTask {
  Task task;
  std::string error;  // text the refusal must contain
  SourceLocation where;
};

struct TaskFixture {
  std::string file;
  Scenario scenario;
  Task valid;
  std::vector<InvalidTask> invalid;
  std::string world{"kinematic"};
  Params world_params;
  Params type_params;
  double time_limit{300.0};
  double time_step{0.05};
  std::uint64_t seed{1};
};

namespace detail {

// A one-task mission over the fixture's scenario, parsed by the real mission loader so the task
// is read exactly as in a mission file; the nodes are shared, so locations stay the fixture's.
inline Mission one_task_mission(const Params& root, const YAML::Node& task) {
  YAML::Node m(YAML::NodeType::Map);
  const YAML::Node& r = root.node();
  for (const char* key : {"arena", "objects", "zones"})
    if (r[key]) m[key] = r[key];
  YAML::Node tasks(YAML::NodeType::Sequence);
  tasks.push_back(task);
  m["tasks"] = tasks;
  return parse_mission(Params(m, root.file()));
}

}  // namespace detail

// Reads a fixture; bad fixtures are InputErrors naming FILE:LINE:COL like any demir input.
inline TaskFixture load_task_fixture(const std::string& path) {
  const Params root(load_yaml_file(path), path);
  if (!root.is_map()) root.fail("a task-type fixture is a mapping {arena, objects, zones, valid, invalid, world, ...}");
  root.allow({"arena", "objects", "zones", "valid", "invalid", "world", "params", "time_limit", "time_step", "seed"});
  TaskFixture f;
  f.file = path;
  if (!root.has("valid")) root.fail("a fixture needs a 'valid' task");
  const Params valid = root.child("valid");
  if (!valid.is_map()) root.fail("valid", "'valid': expected a task mapping {id, type, reqno, relinfo...}");
  Mission m = detail::one_task_mission(root, valid.node());
  f.scenario = m.scenario;
  f.valid = m.tasks().front();
  const Params invalid = root.child("invalid");
  if (!invalid.empty() && !invalid.is_sequence()) root.fail("invalid", "'invalid': expected a list of {task, error}");
  for (std::size_t i = 0; i < invalid.size(); ++i) {
    const Params c = invalid.at(i);
    if (!c.is_map()) c.fail("expected {task: {...}, error: \"text expected in the refusal\"}");
    c.allow({"task", "error"});
    InvalidTask t;
    t.error = c.required_string("error");
    t.where = c.location();
    const Params task = c.child("task");
    if (!task.is_map()) c.fail("task", "'task': expected a task mapping {id, type, reqno, relinfo...}");
    t.task = detail::one_task_mission(root, task.node()).tasks().front();
    f.invalid.push_back(std::move(t));
  }
  const Params world = root.child("world");
  if (!world.empty()) {
    if (world.is_map()) {
      world.allow({"id", "params"});
      f.world = world.required_string("id");
      f.world_params = world.child("params");
    } else {
      f.world = world.as_string();
    }
  }
  f.type_params = root.child("params");
  f.time_limit = root.number("time_limit", f.time_limit, "s");
  f.time_step = root.number("time_step", f.time_step, "s");
  if (!(f.time_limit > 0.0)) root.fail("time_limit", "must be > 0 s");
  if (!(f.time_step > 0.0) || f.time_step > f.time_limit) root.fail("time_step", "must be > 0 s and <= time_limit");
  const long seed = root.integer("seed", 1);
  if (seed < 0) root.fail("seed", "must be >= 0");
  f.seed = static_cast<std::uint64_t>(seed);
  return f;
}

}  // namespace demir::contract
