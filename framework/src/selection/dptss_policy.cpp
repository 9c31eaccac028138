#include "policies.hpp"

namespace demir::selection::detail {

namespace {

// Paper: a full DPTSS on every call (the agent that wants repair uses DptssSelector directly).
class DptssPolicy final : public SelectionPolicy {
 public:
  explicit DptssPolicy(const Params& p) : selector_(DptssOptions::from(p)) {}
  Decision decide(const BeliefSnapshot& s) override {
    selector_.rebuild(s);  // keeps the mission's static graph between calls
    return selector_.decide(s);
  }
  const char* name() const override { return "dptss"; }

 private:
  DptssSelector selector_;
};

}  // namespace

std::unique_ptr<SelectionPolicy> make_dptss_policy(const Params& p) { return std::make_unique<DptssPolicy>(p); }

}  // namespace demir::selection::detail
