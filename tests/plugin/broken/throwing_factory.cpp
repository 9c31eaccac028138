// A well-formed plugin whose factory throws: the loader must report it, not crash.
#include <demir/sdk/register.hpp>

#include <stdexcept>

namespace {
class Throwing final : public demir::TieBreakRule {
 public:
  static void validate_params(const demir::Params&) {}  // its factory throws, not its check
  explicit Throwing(const demir::Params&) { throw std::runtime_error("cannot open /dev/robot0"); }
  bool wins(const demir::AuctionClaim&, const demir::AuctionClaim&) const override { return false; }
};
}  // namespace
DEMIR_REGISTER_TIE_BREAK_RULE(Throwing, "throwing", "1.0.0", "its factory throws", "")
