// A valid plugin of another kind (a cost function), to test the kind check.
#include <demir/sdk/register.hpp>

namespace {
class Zero final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params&) {}  // reads no parameters
  explicit Zero(const demir::Params&) {}
  double cost(const demir::CostQuery&) const override { return 0.0; }
};
}  // namespace
DEMIR_REGISTER_COST_FUNCTION(Zero, "zero-cost", "1.0.0", "every task costs nothing", "cost_function: zero-cost")
