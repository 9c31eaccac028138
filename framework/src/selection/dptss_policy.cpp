#include "policies.hpp"
#include "repairing_selector.hpp"

#include <algorithm>

namespace demir::selection::detail {

namespace {

// DPTSS as the agents call it: once per change of their beliefs; the sets are repaired, not
// rebuilt, between calls (repairing_selector.hpp).
class DptssPolicy final : public SelectionPolicy {
 public:
  explicit DptssPolicy(const Params& p) : selector_(DptssOptions::from(p)) {}
  Decision decide(const BeliefSnapshot& s) override { return selector_.sync(s).decide(s); }
  const char* name() const override { return "dptss"; }

 private:
  RepairingSelector selector_;
};

}  // namespace

std::unique_ptr<SelectionPolicy> make_dptss_policy(const Params& p) { return std::make_unique<DptssPolicy>(p); }

}  // namespace demir::selection::detail
