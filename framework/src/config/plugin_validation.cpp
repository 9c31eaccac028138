// validate_plugins: the checks that need the plugins themselves (docs/config.md, "Validation").
#include "error_list.hpp"

#include <demir/config/run_config.hpp>
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/loader.hpp>
#include <demir/protocol/timing.hpp>

#include <algorithm>
#include <memory>
#include <sstream>

namespace demir {

namespace {

using plugin::Kind;

class Checker {
 public:
  Checker(PluginLoader& loader, MissingPlugin mode) : loader_(loader), mode_(mode) {}

  // Looks the plugin up; a missing one is an error at `where`, or recorded as skipped.
  bool exists(Kind kind, const std::string& id, const SourceLocation& where) {
    try {
      (void)loader_.find(kind, id);
      return true;
    } catch (const PluginError& e) {
      if (mode_ == MissingPlugin::skip) {
        const std::string name = std::string(plugin::to_string(kind)) + " '" + id + "'";
        if (std::find(skipped_.begin(), skipped_.end(), name) == skipped_.end()) skipped_.push_back(name);
      } else {
        errs.add(InputError(where, e.what()));
      }
      return false;
    }
  }

  // Creates it with its parameters, so the plugin's own checks of them run.
  template <class T>
  std::shared_ptr<T> make(const std::string& id, const Params& params, const SourceLocation& where) {
    if (!exists(T::kind, id, where)) return nullptr;
    std::shared_ptr<T> made;
    errs.attempt([&] {
      try {
        made = loader_.create<T>(id, params);
      } catch (const PluginError& e) {
        throw InputError(where, e.what());
      }
    });
    return made;
  }

  // Only the plugin's check of its parameters: for plugins validation must not create.
  void check_params(Kind kind, const std::string& id, const Params& params, const SourceLocation& where) {
    if (!exists(kind, id, where)) return;
    errs.attempt([&] {
      try {
        loader_.validate_params(kind, id, params);
      } catch (const PluginError& e) {
        throw InputError(where, e.what());
      }
    });
  }

  std::vector<std::string> finish() {
    errs.throw_if_any();
    return skipped_;
  }

  detail::ErrorList errs;

 private:
  PluginLoader& loader_;
  MissingPlugin mode_;
  std::vector<std::string> skipped_;
};

const SourceLocation& type_location(const Task& t) { return t.type_where.line > 0 ? t.type_where : t.where; }

// "a, b and c".
std::string listing(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return out.empty() ? "nothing" : out;
}

// A task whose type needs what the world lacks could only fail, stall or be "achieved" falsely.
void check_world_needs(const Task& task, const TaskType& type, const PluginChoice& world,
                       const WorldFeatures& provides, Checker& check) {
  const auto missing = missing_features(type.world_needs(), provides);
  if (missing.empty()) return;
  check.errs.add(InputError(type_location(task), "task '" + task.id + "': a '" + task.type + "' task needs " +
                                                     listing(missing) + ", which world '" + world.id +
                                                     "' does not provide (it provides " +
                                                     listing(feature_names(provides)) + ")"));
}

// Task types and what hangs on them: their validate(), their cost functions, staffing with their
// required capabilities, what they need of the world. `config` is null for a mission checked on
// its own; `world` is null when the world could not be made.
void check_tasks(const Mission& mission, const RunConfig* config, const WorldModel* world, Checker& check) {
  std::map<std::string, std::shared_ptr<TaskType>> types;
  std::map<std::string, std::vector<std::string>> extra_caps;
  for (const Task& task : mission.tasks()) {
    if (types.contains(task.type)) continue;
    Params params;
    if (config) {
      if (const auto it = config->task_type_params.find(task.type); it != config->task_type_params.end())
        params = it->second;
    }
    auto tt = check.make<TaskType>(task.type, params, type_location(task));
    types[task.type] = tt;
    if (!tt) continue;
    extra_caps[task.type] = tt->required_capabilities();
    PluginChoice cost{tt->default_cost_function(), {}, type_location(task)};
    if (config) {
      if (const auto it = config->cost_functions.find(task.type); it != config->cost_functions.end()) cost = it->second;
    }
    if (!cost.id.empty()) (void)check.make<CostFunction>(cost.id, cost.params, cost.where);
  }
  for (const Task& task : mission.tasks()) {
    const auto& tt = types[task.type];
    if (!tt) continue;
    check.errs.attempt([&] {
      try {
        tt->validate(task, mission.scenario);
      } catch (const InputError& e) {
        // An absent relinfo has no place in the file: point at the task instead.
        if (e.where().line > 0) throw;
        throw InputError(task.where, e.message());
      } catch (const InputErrors&) {
        throw;
      } catch (const std::exception& e) {
        throw InputError(task.where, "task type '" + task.type + "' failed to validate task '" + task.id + "': " + e.what());
      }
    });
    if (world) check_world_needs(task, *tt, config->world, world->features(), check);
  }
  if (config) check.errs.attempt([&] { validate_staffing(mission, config->team, extra_caps); });
}

}  // namespace

std::vector<std::string> validate_plugins(const RunConfig& config, PluginLoader& loader, MissingPlugin missing) {
  Checker check(loader, missing);
  // Made, not only checked, for its features(); and set up as the run will, because setup() is
  // where a world refuses what it cannot build (a robot outside the arena, a max_speed its
  // wheels cannot reach, no room to place a robot). A plugin failing there is not bad input: it
  // propagates as the run's would.
  const auto world = check.make<WorldModel>(config.world.id, config.world.params, config.world.where);
  if (world) check.errs.attempt([&] { world->setup(config.mission.scenario, config.team, config.seed); });
  // Created, never opened (a transport touches the network only in open()): its parameters are
  // checked, and its worst delivery delay bounds the auction window (docs/allocation.md, Timing).
  if (const auto transport = check.make<Transport>(config.transport.id, config.transport.params, config.transport.where)) {
    const double delay = transport->max_delivery_delay(), deadline = config.agent.auction_deadline;
    const double needed = protocol::round_trip(delay, config.time_step);
    if (deadline > 0 && deadline < needed) {
      std::ostringstream msg;
      msg << "'auction_deadline' " << deadline << " s is shorter than an announce and its bids take over transport '"
          << config.transport.id << "' (" << needed << " s: 2 x (its worst delivery delay " << delay
          << " s + a time step)): the auction would close before a bid can come back; leave it out to derive it "
             "from the transport";
      const auto& at = config.agent.auction_deadline_where;
      check.errs.add(InputError(at.line > 0 ? at : config.transport.where, msg.str()));
    }
  }
  (void)check.make<TieBreakRule>(config.tie_break.id, config.tie_break.params, config.tie_break.where);
  check_tasks(config.mission, &config, world.get(), check);
  return check.finish();
}

std::vector<std::string> validate_plugins(const Mission& mission, PluginLoader& loader, MissingPlugin missing) {
  Checker check(loader, missing);
  check_tasks(mission, nullptr, nullptr, check);
  return check.finish();
}

}  // namespace demir
