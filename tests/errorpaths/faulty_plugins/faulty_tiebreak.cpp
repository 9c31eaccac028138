// faulty_tiebreak: the larger reqno wins, then the smaller task id; a planted fault
// (fault.hpp) makes it throw.
#include "fault.hpp"

#include <demir/sdk/register.hpp>

namespace {

class FaultyTieBreak final : public demir::TieBreakRule {
 public:
  static void validate_params(const demir::Params& params) { Fault::check_params(params); }
  explicit FaultyTieBreak(const demir::Params& params) : fault_(params, "faulty_tiebreak") {}
  [[nodiscard]] bool wins(const demir::AuctionClaim& a, const demir::AuctionClaim& b) const override {
    fault_.check("wins");
    return a.reqno != b.reqno ? a.reqno > b.reqno : a.task < b.task;
  }

 private:
  Fault fault_;
};

}  // namespace

DEMIR_REGISTER_TIE_BREAK_RULE(FaultyTieBreak, "faulty_tiebreak", "1.0.0",
                              "test plugin: larger reqno, then smaller id; or a planted fault",
                              R"(tie_break: {id: faulty_tiebreak, params: {fail_in: wins, after: 0, throw: own}})")
