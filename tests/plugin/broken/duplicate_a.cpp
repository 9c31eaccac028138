// Two libraries that claim the same id; the first on the search path wins.
#include <demir/sdk/register.hpp>

namespace {
class First final : public demir::TieBreakRule {
 public:
  static void validate_params(const demir::Params&) {}  // reads no parameters
  explicit First(const demir::Params&) {}
  bool wins(const demir::AuctionClaim& a, const demir::AuctionClaim& b) const override { return a.cost < b.cost; }
};
}  // namespace
DEMIR_REGISTER_TIE_BREAK_RULE(First, "twin", "1.0.0", "first of two with the same id", "")
