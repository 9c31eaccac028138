// A task type that keeps every rule of the task-type contract but one: its saved state (a
// correct one, which its restore() really takes up) is longer than a Status message carries
// (protocol::kMaxSavedStateBytes), so no peer could ever resume from it. tests/sdk checks that
// the suite's round trip through the wire (RestoredStateContinuesToCompletion) fails on it.
#include <demir/protocol/message.hpp>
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
  // The tick count, padded past the limit.
  [[nodiscard]] std::string save() const override {
    return "ticks=" + std::to_string(ticks_) + ";" + std::string(demir::protocol::kMaxSavedStateBytes, 'x');
  }
  bool restore(const std::string& saved) override {
    const auto end = saved.find(';');
    if (saved.rfind("ticks=", 0) != 0 || end == std::string::npos || saved.substr(end + 1) != padding()) return false;
    try {
      ticks_ = std::stoi(saved.substr(6, end - 6));
    } catch (const std::exception&) {
      return false;
    }
    return true;
  }

 private:
  static std::string padding() { return std::string(demir::protocol::kMaxSavedStateBytes, 'x'); }
  int ticks_{0};
};

class OversizedState final : public demir::TaskType {
 public:
  static void validate_params(const demir::Params& params) { (void)OversizedState(params); }
  explicit OversizedState(const demir::Params& params) { params.allow({}); }
  void validate(const demir::Task& task, const demir::Scenario&) const override { task.relinfo.allow({}); }
  [[nodiscard]] std::string default_cost_function() const override { return "travel-time"; }
  [[nodiscard]] demir::WorldFeatures world_needs() const override { return {}; }
  [[nodiscard]] std::unique_ptr<demir::TaskExecution> start(const demir::Task&, demir::ExecutionContext&) const override {
    return std::make_unique<Count>();
  }
};

}  // namespace

DEMIR_REGISTER_TASK_TYPE(OversizedState, "contract-broken-oversized-state", "0.0.1",
                         "test-only: a correct saved state too long for a status message", "")
