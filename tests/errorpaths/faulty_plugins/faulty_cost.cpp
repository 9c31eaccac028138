// faulty_cost: every task costs every robot 1 s; a planted fault (fault.hpp) makes it throw.
#include "fault.hpp"

#include <demir/sdk/register.hpp>

namespace {

class FaultyCost final : public demir::CostFunction {
 public:
  static void validate_params(const demir::Params& params) { Fault::check_params(params); }
  explicit FaultyCost(const demir::Params& params) : fault_(params, "faulty_cost") {}
  [[nodiscard]] double cost(const demir::CostQuery&) const override {
    fault_.check("cost");
    return 1.0;
  }

 private:
  Fault fault_;
};

}  // namespace

DEMIR_REGISTER_COST_FUNCTION(FaultyCost, "faulty_cost", "1.0.0", "test plugin: 1 s for any task, or a planted fault",
                             R"(cost_functions: {faulty_task: {id: faulty_cost, params: {fail_in: cost, after: 0, throw: own}}})")
