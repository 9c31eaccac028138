// The policy factory. The three policies share DptssSelector's sets; they differ in how t_s is
// chosen (policies.hpp).
#include "policies.hpp"

namespace demir::selection {

SelectionPolicy::~SelectionPolicy() = default;

std::vector<std::string> selection_policy_names() { return {"dptss", "greedy", "random"}; }

std::unique_ptr<SelectionPolicy> make_selection_policy(const std::string& name, const Params& params) {
  if (name == "dptss") return detail::make_dptss_policy(params);
  if (name == "greedy") return detail::make_greedy_policy(params);
  if (name == "random") return detail::make_random_policy(params);
  std::string msg = "unknown selection policy '" + name + "' (known: dptss, greedy, random)";
  if (const std::string near = nearest(name, selection_policy_names()); !near.empty())
    msg += "; did you mean '" + near + "'?";
  throw InputError(params.location(), msg);
}

}  // namespace demir::selection
