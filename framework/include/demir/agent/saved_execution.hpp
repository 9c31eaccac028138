#pragma once
// A task's execution state as a robot of its coalition last reported it (TaskExecution::save()
// in a Status), kept so that whoever takes the task over can resume it (docs/allocation.md,
// Resuming a task).
#include <string>

namespace demir::agent {

struct SavedExecution {
  std::string state;  // the execution's save() text; "" = nothing to resume from
  std::string robot;  // who saved it: a member of the coalition that was executing the task
  double time{-1.0};  // s, simulated, when its status was sent; newer replaces older
};

}  // namespace demir::agent
