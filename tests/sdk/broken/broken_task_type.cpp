// A task type that breaks every rule of the task-type contract, so tests/sdk can check that
// each contract test really fails on it (a suite that cannot fail proves nothing): it accepts
// any relinfo and any parameter, its default cost function is broken too, its execution never
// ends, never notices a removed object, and its saved state never changes.
#include <demir/sdk/register.hpp>

namespace {

class Forever final : public demir::TaskExecution {
 public:
  demir::Progress step(demir::ExecutionContext& ctx) override {
    ctx.command({});
    demir::Progress p;
    p.in_place = true;
    return p;
  }
  [[nodiscard]] std::string save() const override { return "same"; }
};

class BrokenTaskType final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params&) {}  // accepts any parameter
  explicit BrokenTaskType(const demir::Params&) {}
  void validate(const demir::Task&, const demir::Scenario&) const override {}
  [[nodiscard]] std::string default_cost_function() const override { return "contract-broken-cost"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::optional<demir::Vec2> start_location(const demir::Task&, const demir::WorldView&) const override {
    return demir::Vec2(1.0, 1.0);
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task&, demir::ExecutionContext&) const override {
    return std::make_unique<Forever>();
  }
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(BrokenTaskType, "contract-broken-task", "0.0.1", "test-only: breaks the task-type contract", "")
