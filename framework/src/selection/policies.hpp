#pragma once
// The built-in selection policies, made by name in selection_policy.cpp.
#include <demir/selection/dptss_selector.hpp>
#include <demir/selection/selection_policy.hpp>

#include <memory>

namespace demir::selection::detail {

std::unique_ptr<SelectionPolicy> make_dptss_policy(const Params& p);
std::unique_ptr<SelectionPolicy> make_greedy_policy(const Params& p);
std::unique_ptr<SelectionPolicy> make_random_policy(const Params& p);

// The baselines' common end: the kind of decision for t_s (or -1), else join an understaffed
// coalition like DPTSS does, else idle. Candidates must fit curcs (own task always does).
Decision baseline_decision(const DptssSelector& sel, const BeliefSnapshot& s, int ts);
bool fits_capacity(const BeliefSnapshot& s, int t);

}  // namespace demir::selection::detail
