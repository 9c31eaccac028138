#pragma once
// A task is the paper's septuple <id, type, reqcap, deplist, reqno, relinfo, precinfo>
// (Sariel, Balch, Erdogan, Sec. IV-A), with (reqcap, reqno) generalised to team slots.
#include <demir/config/params.hpp>
#include <demir/core/error.hpp>

#include <limits>
#include <string>
#include <vector>

namespace demir {

// `count` robots that each have every capability in `capabilities`. The paper's single
// (reqcap, reqno) pair is one slot; a task may need several at once, e.g. two pushers and one
// robot with a camera. A robot fills at most one slot of a task.
struct Slot {
  std::vector<std::string> capabilities;  // sorted, unique
  int count{1};
  SourceLocation where;  // where the slot (or the task's reqcap/reqno) was written
};

enum class TaskState {
  open,          // not achieved and nobody executes it
  in_execution,  // a robot or coalition executes it (T_ie)
  achieved,      // final: an achieved task stays achieved
};

DEMIR_API const char* to_string(TaskState s);

// The paper's precinfo: run-time state kept by every robot for contingency handling. Not input.
struct PrecInfo {
  TaskState state{TaskState::open};
  double estimated_achievement_time{std::numeric_limits<double>::infinity()};  // s, simulated
  double execution_cost{std::numeric_limits<double>::infinity()};              // s, current coalition's cost
};

struct Task {
  std::string id;
  std::string type;                // task-type plugin id, e.g. "work", "push"
  std::vector<Slot> slots;         // reqcap/reqno, one or more slots
  std::vector<std::string> deps;   // deplist: ids of the tasks that must be achieved first
  Params relinfo;                  // task-type-specific; validated by the task type
  double reqcs{0.0};               // consumable capacity the task uses per robot (paper's reqcs), units of the team's capacity
  SourceLocation where;            // where the task was declared
  SourceLocation type_where;       // where its `type` was written (plugin errors point here)

  // reqno: total robots needed, the sum of the slots' counts. May change at run time.
  [[nodiscard]] int reqno() const {
    int n = 0;
    for (const auto& s : slots) n += s.count;
    return n;
  }
};

}  // namespace demir
