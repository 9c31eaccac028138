// A task type that keeps every rule of the task-type contract but one: its restore() says yes
// to any state and takes up none of it, so tests/sdk can check that the suite's round trip
// (RestoredStateContinuesToCompletion) really fails on a restore that only pretends.
#include <demir/sdk/register.hpp>

namespace {

class Count final : public demir::TaskExecution {
 public:
  demir::Progress step(demir::ExecutionContext& ctx) override {
    ctx.command({});
    demir::Progress p;
    p.in_place = true;
    if (ctx.coalition_in_place() && ++ticks_ >= 20) p.status = demir::Progress::Status::achieved;
    return p;
  }
  [[nodiscard]] std::string save() const override { return "ticks=" + std::to_string(ticks_); }
  bool restore(const std::string&) override { return true; }

 private:
  int ticks_{0};
};

class PretendsToRestore final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)PretendsToRestore(params); }
  explicit PretendsToRestore(const demir::Params& params) { params.allow({}); }
  void validate(const demir::Task& task, const demir::Scenario&) const override { task.relinfo.allow({}); }
  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task&, demir::ExecutionContext&) const override {
    return std::make_unique<Count>();
  }
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(PretendsToRestore, "contract-broken-restore", "0.0.1",
                         "test-only: restore() accepts any state and takes up none", "")
