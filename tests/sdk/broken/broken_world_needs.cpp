// A task type that keeps the task-type contract but for its world_needs(): it declares it needs
// nothing of the world, yet its robot must drive to a point. Validation would let it run in a
// world without space, where it would never get there: AchievedInAWorldWithOnlyWhatItNeeds
// must fail on it.
#include <demir/control/go_to_pose.hpp>
#include <demir/sdk/register.hpp>

namespace {

class Drive final : public demir::TaskExecution {
 public:
  explicit Drive(demir::Vec2 goal) : go_(goal) {}
  demir::Progress step(demir::ExecutionContext& ctx) override {
    demir::Progress p;
    ctx.command(go_.step(ctx.state()));
    if (go_.done()) p.status = demir::Progress::Status::achieved, p.in_place = true;
    return p;
  }

 private:
  demir::control::GoToPose go_;
};

class UndeclaredSpace final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)UndeclaredSpace(params); }
  explicit UndeclaredSpace(const demir::Params& params) { params.allow({}); }
  void validate(const demir::Task& task, const demir::Scenario&) const override {
    task.relinfo.allow({"goal"});
    (void)task.relinfo.required_vec2("goal");
  }
  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }  // the lie
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext&) const override {
    return std::make_unique<Drive>(task.relinfo.required_vec2("goal"));
  }
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(UndeclaredSpace, "contract-broken-world-needs", "0.0.1",
                         "test-only: needs space but declares it needs nothing of the world", "")
