// A cost function whose validate_params() checks less than its constructor: it knows its key but
// lets any `weight` through, which the constructor then refuses. `demir validate` would pass a
// config that `demir run` refuses: the params contract must catch it.
#include <demir/sdk/register.hpp>

#include <cmath>

namespace {

class BrokenParams final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { params.allow({"weight"}); }
  explicit BrokenParams(const demir::Params& params) {
    params.allow({"weight"});
    weight_ = params.number("weight", 1.0);
  }
  [[nodiscard]] double cost(const demir::CostQuery&) const override { return weight_; }

 private:
  double weight_{1.0};
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(BrokenParams, "contract-broken-params", "0.0.1",
                             "test-only: validate_params() lets through what its constructor refuses",
                             R"(cost_functions:
  work:
    id: contract-broken-params
    params:
      weight: 1.0   # dimensionless (default 1)
)")
