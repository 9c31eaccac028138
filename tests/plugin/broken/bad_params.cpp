// A plugin that refuses its parameters the way real plugins do: through Params.
#include <demir/sdk/register.hpp>

namespace {
class Strict final : public demir::TieBreakRule {
 public:
  static void validate_params(const demir::Params& params) { (void)Strict(params); }
  explicit Strict(const demir::Params& p) {
    p.allow({"threshold"});
    threshold_ = p.required_number("threshold", "s");
  }
  bool wins(const demir::AuctionClaim& a, const demir::AuctionClaim& b) const override { return a.cost + threshold_ < b.cost; }

 private:
  double threshold_{0};
};
}  // namespace
DEMIR_REGISTER_TIE_BREAK_RULE(Strict, "strict", "1.0.0", "refuses unknown or missing parameters", "")
