// A cost function that breaks every rule of the cost-function contract (see
// broken_task_type.cpp for why): negative, falling with distance, different on every call, and
// it accepts any parameter.
#include <demir/sdk/register.hpp>

#include <atomic>

namespace {

class BrokenCost final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params&) {}  // accepts any parameter
  explicit BrokenCost(const demir::Params&) {}
  [[nodiscard]] double cost(const demir::CostQuery& q) const override {
    const demir::Vec2 at = q.type ? q.type->start_location(q.task, q.world).value_or(demir::Vec2::Zero()) : demir::Vec2::Zero();
    return -demir::distance(q.from.position, at) - 1e-3 * static_cast<double>(calls_++);
  }

 private:
  mutable std::atomic<long> calls_{0};
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(BrokenCost, "contract-broken-cost", "0.0.1", "test-only: breaks the cost-function contract", "")
