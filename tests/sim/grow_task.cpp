// Test-only task type `grow`: work for `duration` s once the coalition is in place, but a
// coalition smaller than `needs` reports Progress::reqno_needed = needs (a box that will not
// move), as a push task does at run time. Drives the agents' reqno-change path.
#include <demir/sdk/register.hpp>

namespace {

class GrowExecution final : public demir::TaskExecution {
 public:
  GrowExecution(double duration, int needs) : duration_(duration), needs_(needs) {}
  demir::Progress step(demir::ExecutionContext& ctx) override {
    demir::Progress p;
    p.in_place = true;
    if (!ctx.coalition_in_place()) return p;
    if (static_cast<int>(ctx.coalition().size()) < needs_) {
      p.reqno_needed = needs_;
      p.detail = "too heavy for " + std::to_string(ctx.coalition().size());
      return p;
    }
    worked_ += ctx.dt();
    if (worked_ >= duration_ * (1.0 - 1e-9)) p.status = demir::Progress::Status::achieved;
    return p;
  }

 private:
  double duration_;
  int needs_;
  double worked_{0.0};
};

class Grow final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Grow(params); }
  explicit Grow(const demir::Params& params) { params.allow({}); }
  void validate(const demir::Task& task, const demir::Scenario&) const override {
    task.relinfo.allow({"duration", "needs"});
    (void)task.relinfo.required_number("duration", "s");
    if (task.relinfo.required_integer("needs") < 1) task.relinfo.fail("needs", "must be >= 1");
  }
  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] double estimated_duration(const demir::Task& task, const demir::WorldView&) const override {
    return task.relinfo.number("duration", 0.0, "s");
  }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task,
                                                            demir::ExecutionContext&) const override {
    return std::make_unique<GrowExecution>(task.relinfo.number("duration", 0.0, "s"),
                                           static_cast<int>(task.relinfo.integer("needs", 1)));
  }
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Grow, "grow", "0.1.0", "Test only: needs more robots than declared once started",
                         "task_types: {grow: {}}  # relinfo: {duration: s, needs: robots}")
