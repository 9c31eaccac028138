// Test-only task type "probe", so plugin validation is tested without depending on the real
// task types (built by others, maybe not yet). relinfo: duration (s, required), zone (optional
// zone id). Parameters: require (capabilities every member needs), cost_function (its default).
#include <demir/sdk/register.hpp>

#include <algorithm>

namespace {

class ProbeExecution final : public demir::TaskExecution {
 public:
  explicit ProbeExecution(double duration) : left_(duration) {}
  demir::Progress step(demir::ExecutionContext& ctx) override {
    left_ -= ctx.dt();
    demir::Progress p;
    p.status = left_ <= 0 ? demir::Progress::Status::achieved : demir::Progress::Status::running;
    return p;
  }

 private:
  double left_;
};

class Probe final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)Probe(params); }
  explicit Probe(const demir::Params& params) {
    params.allow({"require", "cost_function"});
    require_ = params.strings("require");
    std::sort(require_.begin(), require_.end());
    cost_ = params.string("cost_function", "probe-cost");
  }

  void validate(const demir::Task& task, const demir::Scenario& scenario) const override {
    task.relinfo.allow({"duration", "zone"});
    (void)task.relinfo.required_number("duration", "s");
    const std::string zone = task.relinfo.string("zone", "");
    if (!zone.empty() && scenario.zone(zone) == nullptr) task.relinfo.fail("zone", "unknown zone '" + zone + "'");
  }
  [[nodiscard]] std::vector<std::string> required_capabilities() const override { return require_; }
  [[nodiscard]] std::string default_cost_function() const override { return cost_; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task& task, demir::ExecutionContext&) const override {
    return std::make_unique<ProbeExecution>(task.relinfo.number("duration", 0.0, "s"));
  }

 private:
  std::vector<std::string> require_;
  std::string cost_;
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(Probe, "probe", "0.1.0", "test-only task type for tests/config", R"(task_types:
  probe:
    require: []              # capabilities every member needs
    cost_function: probe-cost
)")
