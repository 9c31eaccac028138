#pragma once
// The outcome of one task selection (the four decisions of Algorithm 3, with "form a new
// coalition" split into auction and begin_directly).
#include <demir/core/export.hpp>

#include <cstddef>
#include <vector>

namespace demir::selection {

enum class DecisionKind {
  continue_current,  // t_s is the robot's current task: keep executing it
  begin_directly,    // t_s needs one robot and no other alive robot is suitable: start, no auction
  auction,           // offer an auction for t_s (form a coalition, or claim a reqno=1 task others could do)
  join,              // join the coalition already executing `task`
  idle,              // nothing to do now (e.g. waiting for a critical task to become active)
};

DEMIR_API const char* to_string(DecisionKind k);

struct Decision {
  DecisionKind kind{DecisionKind::idle};
  int task{-1};  // the selected task (dense index); -1 when idle

  // Diagnostics. `rough_schedule` holds the head of S_R made of active tasks (at most the
  // policy's `schedule_preview` entries): the part t_s is chosen from. The whole S_R, with its
  // inactive tail, is DptssSelector::rough_schedule().
  std::vector<int> rough_schedule;
  std::size_t rough_schedule_size{0};  // |S_R| = |T_E|
  std::size_t eligible{0};             // |T_E|
  std::size_t active{0};               // |T_A|
  std::vector<int> critical;           // L_C, most critical first (first `schedule_preview` entries)
  std::size_t critical_size{0};        // |L_C|
  bool achievable{true};               // Algorithm 2: curcs covers every critical task's reqcs

  friend bool operator==(const Decision&, const Decision&) = default;
};

}  // namespace demir::selection
