#pragma once
// Whether a robot could take part in a task at all: it fills one of the task's slots and has
// every capability the task's type always needs (a gripper to pick up). Cost functions answer
// +infinity otherwise.
#include <demir/interfaces/cost_function.hpp>
#include <demir/interfaces/task_type.hpp>

#include <algorithm>

namespace demir::planning {

inline bool eligible(const CostQuery& q) {
  if (q.type != nullptr) {
    auto extra = q.type->required_capabilities();
    std::sort(extra.begin(), extra.end());
    extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
    if (!q.robot.has_all(extra)) return false;
  }
  if (q.task.slots.empty()) return true;
  return std::any_of(q.task.slots.begin(), q.task.slots.end(),
                     [&](const Slot& s) { return q.robot.has_all(s.capabilities); });
}

}  // namespace demir::planning
