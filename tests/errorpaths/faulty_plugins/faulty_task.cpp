// faulty_task: the coalition works together for `relinfo.duration` seconds, anywhere (as `work`
// without a location); a planted fault (fault.hpp) makes it throw, from the type's calls or
// from an execution's step.
#include "fault.hpp"

#include <demir/sdk/register.hpp>

namespace {

class FaultyExecution final : public demir::TaskExecution {
 public:
  FaultyExecution(const Fault& fault, double duration) : fault_(fault), duration_(duration) {}
  demir::Progress step(demir::ExecutionContext& ctx) override {
    fault_.check("step");
    demir::Progress p;
    ctx.command({});
    p.in_place = true;
    if (!ctx.coalition_in_place()) return p;
    worked_ += ctx.dt();
    if (worked_ >= duration_ * (1.0 - 1e-9)) p.status = demir::Progress::Status::achieved;
    return p;
  }

 private:
  const Fault& fault_;
  double duration_, worked_{0.0};
};

class FaultyTask final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { Fault::check_params(params); }
  explicit FaultyTask(const demir::Params& params) : fault_(params, "faulty_task") {}
  void validate(const demir::Task& task, const demir::Scenario&) const override {
    fault_.check("validate");
    task.relinfo.allow({"duration"});
    (void)task.relinfo.number("duration", 1.0, "s");
  }
  [[nodiscard]] demir::WorldFeatures world_needs() const override {
    fault_.check("world_needs");
    return {};
  }
  [[nodiscard]] std::string default_cost_function() const override {
    fault_.check("default_cost_function");
    return "faulty_cost";
  }
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView&) const override {
    fault_.check("estimated_duration");
    return task.relinfo.number("duration", 1.0, "s");
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task,
                                                            demir::ExecutionContext&) const override {
    fault_.check("start");
    return std::make_unique<FaultyExecution>(fault_, task.relinfo.number("duration", 1.0, "s"));
  }

 private:
  Fault fault_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(FaultyTask, "faulty_task", "1.0.0", "test plugin: work anywhere for a duration, or a planted fault",
                         R"(task_types: {faulty_task: {fail_in: step, after: 0, throw: own}}   # relinfo: {duration: 1}   # s)")
