// GPR, Greatest Resource Requirement (Brucker & Knust; Sec. IV-D of the paper): between
// conflicting auctions for different tasks, the task that needs more robots wins, because it is
// the harder one to staff later. Ties: the lower announced cost, then the lower auctioneer id.
#include <demir/sdk/register.hpp>

#include <cmath>

namespace {

class Gpr final : public demir::TieBreakRule {
 public:
  static void validate_params(const demir::Params& params) { (void)Gpr(params); }
  explicit Gpr(const demir::Params& params) {
    params.allow({"cost_epsilon"});
    epsilon_ = params.number("cost_epsilon", 1e-9, "s");
  }

  [[nodiscard]] bool wins(const demir::AuctionClaim& a, const demir::AuctionClaim& b) const override {
    if (a.reqno != b.reqno) return a.reqno > b.reqno;
    // Costs within epsilon count as equal so that rounding cannot make two robots disagree.
    const double qa = quantise(a.cost), qb = quantise(b.cost);
    if (qa != qb) return qa < qb;
    if (a.auctioneer != b.auctioneer) return a.auctioneer < b.auctioneer;
    return a.task < b.task;
  }

 private:
  // Quantising (rather than comparing |a-b| < eps) keeps the order transitive.
  [[nodiscard]] double quantise(double c) const { return epsilon_ > 0 ? std::floor(c / epsilon_) : c; }
  double epsilon_{1e-9};
};

}  // namespace

DEMIR_REGISTER_TIE_BREAK_RULE(Gpr, "gpr", "1.0.0",
                              "Greatest Resource Requirement: the task needing more robots wins, then lower cost, then lower robot id",
                              R"(tie_break:
  id: gpr
  params:
    cost_epsilon: 1.0e-9   # s; costs closer than this count as equal (default 1e-9)
)")
