#pragma once
// A SelectionPolicy answers "what should I do now?" for one robot from its beliefs. It is a pure
// function of the snapshot: no I/O, no clock, no randomness beyond a seed in its params.
#include <demir/config/params.hpp>
#include <demir/selection/belief_snapshot.hpp>
#include <demir/selection/decision.hpp>

#include <memory>
#include <string>
#include <vector>

namespace demir::selection {

class DEMIR_API SelectionPolicy {
 public:
  virtual ~SelectionPolicy();
  // Throws InputError when the snapshot is inconsistent (see BeliefSnapshot::validate).
  [[nodiscard]] virtual Decision decide(const BeliefSnapshot& snapshot) = 0;
  [[nodiscard]] virtual const char* name() const = 0;
};

// "dptss" (the paper, default), "greedy" (cheapest active task now) or "random" (a seeded
// uniform pick among the active tasks). Unknown names and unknown params are InputErrors.
DEMIR_API std::unique_ptr<SelectionPolicy> make_selection_policy(const std::string& name, const Params& params);
DEMIR_API std::vector<std::string> selection_policy_names();

}  // namespace demir::selection
