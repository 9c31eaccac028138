// Two libraries that claim the same id; the first on the search path wins.
#include <demir/sdk/register.hpp>

namespace {
class Second final : public demir::TieBreakRule {
 public:
  static void validate_params(const demir::Params&) {}  // reads no parameters
  explicit Second(const demir::Params&) {}
  bool wins(const demir::AuctionClaim& a, const demir::AuctionClaim& b) const override { return a.cost < b.cost; }
};
}  // namespace
DEMIR_REGISTER_TIE_BREAK_RULE(Second, "twin", "2.0.0", "second of two with the same id", "")
