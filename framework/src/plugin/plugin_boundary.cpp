#include "plugin_boundary.hpp"

#include <demir/core/error.hpp>
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>
#include <demir/interfaces/tie_break_rule.hpp>
#include <demir/interfaces/transport.hpp>
#include <demir/interfaces/world_model.hpp>
#include <demir/plugin/plugin_failure.hpp>

#include <utility>

namespace demir::detail {

void rethrow_from_plugin(const std::string& kind, const std::string& id, const char* call) {
  // Copies, made here: the object the plugin threw may have its type, vtable or destructor in
  // the plugin's library (its own exception class, or an inline one such as InputError's).
  try {
    throw;
  } catch (const InputErrors& e) {
    throw InputErrors(e.errors());
  } catch (const InputError& e) {
    throw InputError(e);
  } catch (const PluginFailure& e) {
    throw PluginFailure(e);  // a nested plugin's, already attributed
  } catch (const PluginError& e) {
    throw PluginError(e.what());
  } catch (const std::exception& e) {
    throw PluginFailure(kind, id, call, e.what());
  } catch (...) {
    throw PluginFailure(kind, id, call, "threw something that is not a std::exception");
  }
}

namespace {

// Who is behind a wrapper, and the one way each wrapper calls across.
struct Origin {
  std::string kind, id;

  template <class F>
  decltype(auto) call(const char* name, F&& f) const {
    try {
      return std::forward<F>(f)();
    } catch (...) {
      rethrow_from_plugin(kind, id, name);
    }
  }
};

class GuardedExecution final : public TaskExecution {
 public:
  GuardedExecution(Origin origin, std::shared_ptr<const TaskType> type, std::unique_ptr<TaskExecution> inner)
      : origin_(std::move(origin)), type_(std::move(type)), inner_(std::move(inner)) {}
  Progress step(ExecutionContext& ctx) override {
    return origin_.call("TaskExecution::step()", [&] { return inner_->step(ctx); });
  }
  [[nodiscard]] std::string save() const override {
    return origin_.call("TaskExecution::save()", [&] { return inner_->save(); });
  }
  bool restore(const std::string& saved) override {
    return origin_.call("TaskExecution::restore()", [&] { return inner_->restore(saved); });
  }

 private:
  Origin origin_;
  std::shared_ptr<const TaskType> type_;  // holds the plugin's library while its execution lives
  std::unique_ptr<TaskExecution> inner_;
};

class GuardedTaskType final : public TaskType {
 public:
  GuardedTaskType(Origin origin, std::shared_ptr<TaskType> inner) : origin_(std::move(origin)), inner_(std::move(inner)) {}
  void validate(const Task& task, const Scenario& scenario) const override {
    origin_.call("validate()", [&] { inner_->validate(task, scenario); });
  }
  [[nodiscard]] std::vector<std::string> required_capabilities() const override {
    return origin_.call("required_capabilities()", [&] { return inner_->required_capabilities(); });
  }
  [[nodiscard]] WorldFeatures world_needs() const override {
    return origin_.call("world_needs()", [&] { return inner_->world_needs(); });
  }
  [[nodiscard]] std::string default_cost_function() const override {
    return origin_.call("default_cost_function()", [&] { return inner_->default_cost_function(); });
  }
  [[nodiscard]] std::optional<Vec2> start_location(const Task& task, const WorldView& world) const override {
    return origin_.call("start_location()", [&] { return inner_->start_location(task, world); });
  }
  [[nodiscard]] std::optional<Vec2> final_location(const Task& task, const WorldView& world) const override {
    return origin_.call("final_location()", [&] { return inner_->final_location(task, world); });
  }
  [[nodiscard]] bool can_begin(const Task& task, const RobotState& state) const override {
    return origin_.call("can_begin()", [&] { return inner_->can_begin(task, state); });
  }
  [[nodiscard]] double estimated_duration(const Task& task, const WorldView& world) const override {
    return origin_.call("estimated_duration()", [&] { return inner_->estimated_duration(task, world); });
  }
  [[nodiscard]] std::unique_ptr<TaskExecution> start(const Task& task, ExecutionContext& ctx) const override {
    auto made = origin_.call("start()", [&] { return inner_->start(task, ctx); });
    if (!made) return made;
    return std::make_unique<GuardedExecution>(origin_, inner_, std::move(made));
  }

 private:
  Origin origin_;
  std::shared_ptr<TaskType> inner_;
};

class GuardedCostFunction final : public CostFunction {
 public:
  GuardedCostFunction(Origin origin, std::shared_ptr<CostFunction> inner)
      : origin_(std::move(origin)), inner_(std::move(inner)) {}
  [[nodiscard]] double cost(const CostQuery& query) const override {
    return origin_.call("cost()", [&] { return inner_->cost(query); });
  }

 private:
  Origin origin_;
  std::shared_ptr<CostFunction> inner_;
};

class GuardedTieBreakRule final : public TieBreakRule {
 public:
  GuardedTieBreakRule(Origin origin, std::shared_ptr<TieBreakRule> inner)
      : origin_(std::move(origin)), inner_(std::move(inner)) {}
  [[nodiscard]] bool wins(const AuctionClaim& a, const AuctionClaim& b) const override {
    return origin_.call("wins()", [&] { return inner_->wins(a, b); });
  }

 private:
  Origin origin_;
  std::shared_ptr<TieBreakRule> inner_;
};

class GuardedTransport final : public Transport {
 public:
  GuardedTransport(Origin origin, std::shared_ptr<Transport> inner) : origin_(std::move(origin)), inner_(std::move(inner)) {}
  void open(const std::vector<std::string>& robots, const std::vector<std::string>& local,
            const TransportEnvironment& env, std::uint64_t seed) override {
    origin_.call("open()", [&] { inner_->open(robots, local, env, seed); });
  }
  void send(const Envelope& message) override {
    origin_.call("send()", [&] { inner_->send(message); });
  }
  std::vector<Envelope> receive(const std::string& robot) override {
    return origin_.call("receive()", [&] { return inner_->receive(robot); });
  }
  std::vector<std::shared_ptr<const Envelope>> receive_shared(const std::string& robot) override {
    return origin_.call("receive_shared()", [&] { return inner_->receive_shared(robot); });
  }
  void receive_view(const std::string& robot, std::vector<const Envelope*>& out,
                    std::vector<std::shared_ptr<const Envelope>>& hold) override {
    origin_.call("receive_view()", [&] { inner_->receive_view(robot, out, hold); });
  }
  [[nodiscard]] double max_delivery_delay() const override {
    return origin_.call("max_delivery_delay()", [&] { return inner_->max_delivery_delay(); });
  }
  [[nodiscard]] double range() const override {
    return origin_.call("range()", [&] { return inner_->range(); });
  }
  [[nodiscard]] std::optional<double> next_delivery() const override {
    return origin_.call("next_delivery()", [&] { return inner_->next_delivery(); });
  }
  [[nodiscard]] TransportStats stats() const override {
    return origin_.call("stats()", [&] { return inner_->stats(); });
  }
  void close() override {
    origin_.call("close()", [&] { inner_->close(); });
  }
  bool inject_raw(const std::string& robot, const std::string& bytes) override {
    return origin_.call("inject_raw()", [&] { return inner_->inject_raw(robot, bytes); });
  }

 private:
  Origin origin_;
  std::shared_ptr<Transport> inner_;
};

class GuardedWorldModel final : public WorldModel {
 public:
  GuardedWorldModel(Origin origin, std::shared_ptr<WorldModel> inner)
      : origin_(std::move(origin)), inner_(std::move(inner)) {}
  [[nodiscard]] Features features() const override {
    return origin_.call("features()", [&] { return inner_->features(); });
  }
  void setup(const Scenario& scenario, const Team& team, std::uint64_t seed) override {
    origin_.call("setup()", [&] { inner_->setup(scenario, team, seed); });
  }
  void step(double dt) override {
    origin_.call("step()", [&] { inner_->step(dt); });
  }
  [[nodiscard]] double time() const override {
    return origin_.call("time()", [&] { return inner_->time(); });
  }
  [[nodiscard]] RobotState robot(const std::string& id) const override {
    return origin_.call("robot()", [&] { return inner_->robot(id); });
  }
  void command(const std::string& id, const RobotCommand& cmd) override {
    origin_.call("command()", [&] { inner_->command(id, cmd); });
  }
  void disable(const std::string& id) override {
    origin_.call("disable()", [&] { inner_->disable(id); });
  }
  [[nodiscard]] std::optional<Pose2> object_pose(const std::string& id) const override {
    return origin_.call("object_pose()", [&] { return inner_->object_pose(id); });
  }
  void remove_object(const std::string& id) override {
    origin_.call("remove_object()", [&] { inner_->remove_object(id); });
  }

 private:
  Origin origin_;
  std::shared_ptr<WorldModel> inner_;
};

template <class Guard, class Interface>
std::shared_ptr<Plugin> wrap(Origin origin, std::shared_ptr<Plugin> made) {
  // The loader checked the manifest's kind, and the registration macro that the class derives
  // from Interface: the downcast is safe without RTTI across libraries.
  return std::make_shared<Guard>(std::move(origin), std::static_pointer_cast<Interface>(std::move(made)));
}

}  // namespace

std::shared_ptr<Plugin> guard_plugin(plugin::Kind kind, const std::string& id, std::shared_ptr<Plugin> made) {
  Origin origin{plugin::to_string(kind), id};
  switch (kind) {
    case plugin::Kind::task_type: return wrap<GuardedTaskType, TaskType>(std::move(origin), std::move(made));
    case plugin::Kind::cost_function: return wrap<GuardedCostFunction, CostFunction>(std::move(origin), std::move(made));
    case plugin::Kind::tie_break_rule: return wrap<GuardedTieBreakRule, TieBreakRule>(std::move(origin), std::move(made));
    case plugin::Kind::transport: return wrap<GuardedTransport, Transport>(std::move(origin), std::move(made));
    case plugin::Kind::world_model: return wrap<GuardedWorldModel, WorldModel>(std::move(origin), std::move(made));
  }
  return made;
}

}  // namespace demir::detail
