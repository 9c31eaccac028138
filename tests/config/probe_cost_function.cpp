// Test-only cost function "probe-cost": the straight-line distance, for tests/config.
#include <demir/sdk/register.hpp>

namespace {

class ProbeCost final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { (void)ProbeCost(params); }
  explicit ProbeCost(const demir::Params& params) {
    params.allow({"scale"});
    scale_ = params.number("scale", 1.0, "s/m");
  }
  [[nodiscard]] double cost(const demir::CostQuery& q) const override { return scale_ * q.from.position.norm(); }

 private:
  double scale_{1.0};
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(ProbeCost, "probe-cost", "0.1.0", "test-only cost function for tests/config",
                             R"(cost_functions:
  probe: {id: probe-cost, params: {scale: 1.0}}   # s/m
)")
